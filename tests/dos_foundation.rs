//! The foundation, checked in DOSBox: the MZ file, the self-test, the panic path, the
//! command line, and the 386-only instruction set.

mod common;

use common::{Report, built, file, run_game};
use magic_rays::hash::fnv1a;
use magic_rays_tools::mz::{self, MzHeader};

#[test]
fn the_exe_is_an_mz_file_whose_header_matches_its_length() {
    let exe = &built().bytes;
    assert_eq!(&exe[..2], b"MZ");
    let header = MzHeader::parse(exe).expect("a valid MZ header");
    assert_eq!(header.file_len as usize, exe.len());
    assert!(
        exe.len() > 65536,
        "the packed data makes the file larger than a segment"
    );
    assert_eq!((header.cs, header.ip), (0, 0), "DOS starts the load guard");
    let code_paragraph = ((built().code_ranges[0].0 - mz::HEADER_LEN) / 16) as u16;
    assert!(
        header.ss > code_paragraph,
        "the data segment follows the code segment"
    );
    let code_paragraphs = u32::from(header.ss - code_paragraph);
    let sizes = built().sizes;
    assert_eq!(
        code_paragraphs,
        sizes.code.div_ceil(16)
            + sizes.cold_code.div_ceil(16)
            + sizes.menus_code.div_ceil(16)
            + sizes.cold_window.div_ceil(16),
        "the main, the cold and the menus code segment and the menus image's data block \
         (as long as the cold window), each from a paragraph"
    );
    assert_eq!(
        u32::from(header.sp),
        built().sizes.data_total,
        "SP at the top of the stack"
    );
}

#[test]
fn selftest_passes_in_dosbox_and_agrees_with_the_host() {
    let outcome = run_game("/selftest", &[]);
    let report = Report::parse(file(&outcome, "SELFTEST.TXT"));
    assert_eq!(report.get("result"), "pass", "{}", report.text);
    assert_eq!(outcome.exit_code, 0);

    // The far data: more than 64 KiB, hashed in DOS through far segments.
    let pack = &built().pack;
    assert!(
        pack.len() > 65536,
        "the pack must span more than one segment"
    );
    assert_eq!(report.number("far_bytes"), pack.len() as u64);
    assert_eq!(report.get("far_checksum"), format!("{:08x}", fnv1a(pack)));

    // The pack as DOS read it: its checksum and every section's size, as the host packed it.
    let host_pack = magic_rays::pack::Pack::open(&pack[..]).expect("the built pack opens");
    assert_eq!(report.get("pack"), "ok");
    assert_eq!(
        report.get("pack_checksum"),
        format!("{:08x}", host_pack.checksum())
    );
    assert_eq!(
        report.number("pack_sections"),
        host_pack.sections().len() as u64
    );
    for section in host_pack.sections() {
        let tag = String::from_utf8_lossy(section.tag.trim_ascii_end()).into_owned();
        let key = format!("pack_section_{tag}");
        assert_eq!(report.number(&key), u64::from(section.len), "{key}");
    }

    // The machine checks.
    assert_eq!(report.get("vga"), "present");
    let (major, minor) = report
        .get("dos_version")
        .split_once('.')
        .expect("major.minor");
    assert!(major.parse::<u8>().unwrap() >= 3, "DOS {major}.{minor}");

    // The near segment: what DOS sees is what the build reported, and it fits.
    let sizes = built().sizes;
    assert_eq!(report.number("near_code"), u64::from(sizes.code));
    assert_eq!(report.number("near_data"), u64::from(sizes.data));
    assert_eq!(report.number("near_bss"), u64::from(sizes.bss));
    assert_eq!(report.number("near_stack"), u64::from(sizes.stack));
    assert_eq!(
        report.number("near_data_total"),
        u64::from(sizes.data_total)
    );
    assert!(report.number("near_data_total") < 65536);
    assert!(report.number("near_code") <= 65536);
    let code = u32::from_str_radix(report.get("code_segment"), 16).unwrap();
    let data = u32::from_str_radix(report.get("data_segment"), 16).unwrap();
    assert_eq!(
        data - code,
        sizes.code.div_ceil(16)
            + sizes.cold_code.div_ceil(16)
            + sizes.menus_code.div_ceil(16)
            + sizes.cold_window.div_ceil(16),
        "DS right after the code segments and the menus image's data block in memory"
    );
    let cold = u32::from_str_radix(report.get("cold_segment"), 16).unwrap();
    assert_eq!(
        cold - code,
        sizes.code.div_ceil(16),
        "the cold segment after the main one"
    );
    assert_eq!(report.number("cold_code"), u64::from(sizes.cold_code));
    assert_eq!(report.get("near_fits"), "yes");

    // The stack: its canary survived the self-test (which renders every scene), and the
    // deepest use leaves a margin.
    assert_eq!(report.get("stack_canary"), "intact");
    let deepest = report.number("stack_deepest");
    assert!(deepest > 256, "the self-test used the stack: {deepest}");
    assert_eq!(
        report.number("stack_margin"),
        u64::from(sizes.stack) - deepest
    );
    assert!(report.number("stack_margin") >= 2048, "{}", report.text);
}

#[test]
fn a_panic_returns_to_text_mode_with_its_message_and_dos_still_works() {
    let outcome = run_game("/panic", &["MAGICRAY.EXE /probe", "ECHO ALIVE >ALIVE.TXT"]);
    assert_eq!(outcome.exit_code, 3, "output: {:?}", outcome.stdout);
    assert!(
        outcome
            .stdout
            .contains("MAGICRAY panic: forced by the /panic switch"),
        "{:?}",
        outcome.stdout
    );
    // The switch is served by the cold code segment: its panic came back through the far
    // call and ended the program from the main one.
    assert!(
        outcome.stdout.contains("src/dos/cold.rs:"),
        "{:?}",
        outcome.stdout
    );
    let probe = Report::parse(file(&outcome, "PROBE.TXT"));
    assert_eq!(probe.get("video_mode"), "03", "back in 80x25 text mode");
    assert_eq!(
        String::from_utf8_lossy(file(&outcome, "ALIVE.TXT")).trim(),
        "ALIVE"
    );
    // The switch opens PANIC.TXT (as PANIC.TX$) before it panics: the way out deleted it.
    let names: Vec<&String> = outcome.files.keys().collect();
    assert!(
        !names.iter().any(|name| name.starts_with("PANIC.")),
        "a file half written at the panic was left: {names:?}"
    );
}

#[test]
fn an_unknown_switch_prints_the_usage_and_fails() {
    let outcome = run_game("/warp", &[]);
    assert_eq!(outcome.exit_code, 1);
    assert!(
        outcome.stdout.contains("unknown switch /warp"),
        "{:?}",
        outcome.stdout
    );
    assert!(
        outcome.stdout.contains("usage: MAGICRAY"),
        "{:?}",
        outcome.stdout
    );
}

/// Mnemonics of instructions that need a 486 or later (or an FPU, which a 386 may lack).
/// `ud2` is not among them: LLVM emits it as a trap on paths that cannot run, and on a 386
/// its opcode raises the same invalid-opcode exception, which is all a trap needs.
const NOT_ON_A_386: &[&str] = &[
    "bswap", "cmpxchg", "xadd", "invd", "wbinvd", "invlpg", "cpuid", "rdtsc", "rdmsr", "wrmsr",
    "rdpmc", "rsm", "cmov", "fcomi", "fucomi", "sysenter", "sysexit", "syscall", "movnti",
    "prefetch", "fxsave", "fxrstor", "emms", "movd", "movq", "xmm", "popcnt", "lzcnt", "tzcnt",
    "f2xm1", "fld", "fst", "fadd", "fmul", "fdiv", "fsub", "fild", "fist",
];

/// The disassembly of the code segment at file offsets `start..end`, one instruction a line,
/// at the addresses the CPU sees (offset 0 is the segment's first byte).
fn disassembly(start: usize, end: usize) -> String {
    let path = magic_rays_tools::exe::exe_path().with_file_name(format!("segment-{start:x}.bin"));
    std::fs::write(&path, &built().bytes[start..end]).expect("the segment's bytes written");
    let output = std::process::Command::new("objdump")
        .args(["-D", "-b", "binary", "-m", "i8086"])
        .arg(&path)
        .output()
        .expect("objdump (binutils) is needed for this test");
    assert!(output.status.success());
    String::from_utf8_lossy(&output.stdout).into_owned()
}

/// The instructions of a listing: (address, text).
fn instructions(listing: &str) -> impl Iterator<Item = (usize, &str)> {
    listing.lines().filter_map(|line| {
        let mut columns = line.split('\t');
        let (Some(address), Some(_bytes), Some(text)) =
            (columns.next(), columns.next(), columns.next())
        else {
            return None;
        };
        let address = usize::from_str_radix(address.trim().trim_end_matches(':'), 16).ok()?;
        Some((address, text))
    })
}

#[test]
fn the_code_holds_no_instruction_a_386_lacks() {
    for &(start, end) in &built().code_ranges {
        let listing = disassembly(start, end);
        let mut count = 0;
        for (_, text) in instructions(&listing) {
            count += 1;
            let mnemonic = text.split_whitespace().next().unwrap_or("");
            for bad in NOT_ON_A_386 {
                assert!(
                    !mnemonic.starts_with(bad),
                    "a 486-or-later instruction in the code: {text}"
                );
            }
        }
        assert!(
            count > 1000,
            "the listing has too few instructions: {count}"
        );
    }
}

/// The file offset a near `call` or `jmp` goes to, if the instruction is one with a
/// direct target (`objdump -m i8086` prints it as an address in the file).
fn near_target(text: &str) -> Option<usize> {
    let mut words = text.split_whitespace();
    let mnemonic = words.next()?;
    let branch = mnemonic.starts_with('j') || mnemonic.starts_with("call") || mnemonic == "loop";
    if !branch || mnemonic.starts_with("ljmp") || mnemonic.starts_with("lcall") {
        return None;
    }
    let operand = words.next()?;
    usize::from_str_radix(operand.strip_prefix("0x")?, 16).ok()
}

#[test]
fn every_near_call_and_jump_stays_inside_its_own_code_segment() {
    // The segments meet only at the far call into the cold segment's entry
    // (src/dos/segments.rs): a near branch that left its segment would run the other's code.
    let ranges = &built().code_ranges;
    assert_eq!(
        ranges.len(),
        3,
        "the main, the cold and the menus code segment"
    );
    for &(start, end) in ranges {
        let listing = disassembly(start, end);
        let mut branches = 0;
        for (address, text) in instructions(&listing) {
            let Some(target) = near_target(text) else {
                continue;
            };
            branches += 1;
            assert!(
                target < end - start,
                "a near branch at {address:#x} leaves its segment ({} bytes): {text}",
                end - start
            );
        }
        assert!(branches > 500, "too few branches found: {branches}");
    }
    // The compiled scalers are entered by `call far [ss:ecx]` (src/dos/vga.rs); every other
    // far call of the main segment goes to the cold one.
    let far_calls: Vec<String> = instructions(&disassembly(ranges[0].0, ranges[0].1))
        .filter(|(_, text)| text.starts_with("lcall") && !text.contains("%ss:"))
        .map(|(address, text)| format!("{address:#x} {text}"))
        .collect();
    assert_eq!(
        far_calls.len(),
        1,
        "the main segment reaches the cold one through one far call only: {far_calls:?}"
    );
}
