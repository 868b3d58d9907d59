//! The sound cards found as DOS games found them, in the machine's DOSBox: `/probe` and
//! `/selftest` report an AdLib (the OPL's timer test) and a Sound Blaster (from `BLASTER`,
//! a DSP reset and its version) on the emulator's own PC, with DOSBox's default Sound
//! Blaster 16 at A220 I7 D1 (DSP 4.05); and nothing on a PC with neither card, where
//! `BLASTER` is unset, or set to a card that does not answer, or to one it cannot be.

mod common;

use common::{Report, built, file};
use magic_rays_tools::dosbox::{self, Outcome, Run};

/// `MAGICRAY args` after the DOS commands `before`, on a PC with `settings` past the
/// machine's own.
fn run(args: &str, before: &[&str], settings: &[(&'static str, &str)]) -> Outcome {
    let mut run = Run::new("MAGICRAY.EXE", built().bytes.clone(), args);
    run.before = before.iter().map(|line| line.to_string()).collect();
    run.settings = settings
        .iter()
        .map(|&(name, value)| (name, value.to_owned()))
        .collect();
    dosbox::run(&run).unwrap_or_else(|e| panic!("MAGICRAY {args}: {e}"))
}

#[test]
fn the_emulators_sound_blaster_16_and_adlib_are_found() {
    for (args, report_name) in [("/probe", "PROBE.TXT"), ("/selftest", "SELFTEST.TXT")] {
        let outcome = run(args, &["SET BLASTER=A220 I7 D1 H5 T6"], &[]);
        let report = Report::parse(file(&outcome, report_name));
        assert_eq!(report.get("adlib"), "yes", "{args}: {}", report.text);
        assert_eq!(report.get("blaster"), "found", "{args}: {}", report.text);
        assert_eq!(report.get("blaster_port"), "220");
        assert_eq!(report.get("blaster_irq"), "7");
        assert_eq!(report.get("blaster_dma"), "1");
        assert_eq!(report.get("dsp_major"), "4", "a Sound Blaster 16");
        assert_eq!(report.get("dsp_minor"), "5");
    }
}

#[test]
fn a_pc_without_the_cards_has_none_found() {
    let without = [("sblaster.sbtype", "none"), ("sblaster.oplmode", "none")];
    // `SET BLASTER=` with nothing after it removes the variable.
    let probe = |blaster: &str| {
        let outcome = run("/probe", &[&format!("SET BLASTER={blaster}")], &without);
        Report::parse(file(&outcome, "PROBE.TXT"))
    };
    let unset = probe("");
    assert_eq!(unset.get("adlib"), "no", "{}", unset.text);
    assert_eq!(unset.get("blaster"), "none", "{}", unset.text);
    let silent = probe("A220 I7 D1");
    assert_eq!(silent.get("blaster"), "silent", "{}", silent.text);
    assert_eq!(silent.get("blaster_port"), "220");
    assert!(!silent.values.contains_key("dsp_major"), "{}", silent.text);
    let bad = probe("A220 I4 D1");
    assert_eq!(bad.get("blaster"), "bad", "{}", bad.text);
}
