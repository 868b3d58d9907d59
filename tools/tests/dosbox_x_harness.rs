//! The DOSBox-X harness, end to end: tiny hand-assembled .COM programs run in DOSBox-X
//! through `magic_rays_tools::dosbox_x`, and the test checks what they wrote, their exit
//! code, that scheduled keys reach them, and that a hung program is stopped.
//!
//! The programs are assembled here, byte by byte, so the harness can be tested before the
//! game's EXE exists and without any assembler on the machine. The tests need Node and
//! `npm ci --prefix tests/node`; without them they fail with a message saying so.

use std::path::{Path, PathBuf};
use std::time::Duration;

use magic_rays_tools::dosbox_x::{
    self, Backend, KeyAction, KeyEvent, MouseAction, MouseEvent, Request, glfw, key_schedule,
    mouse_schedule, parse_runner_stdout, runner_args,
};

/// Where DOS loads a .COM program in its segment.
const COM_ORIGIN: u16 = 0x100;

/// A real-mode .COM program under construction: 8086 code, then its data. Instructions that
/// refer to data get the data's final address patched in when the program is finished,
/// because the data's place depends on the code's length.
struct ComProgram {
    code: Vec<u8>,
    data: Vec<u8>,
    /// (position of a 16-bit address in `code`, offset of its target in `data`)
    data_references: Vec<(usize, usize)>,
}

/// The place of a piece of data in a [`ComProgram`].
#[derive(Clone, Copy)]
struct Data(usize);

impl ComProgram {
    fn new() -> Self {
        ComProgram {
            code: Vec::new(),
            data: Vec::new(),
            data_references: Vec::new(),
        }
    }

    fn data(&mut self, bytes: &[u8]) -> Data {
        let offset = self.data.len();
        self.data.extend_from_slice(bytes);
        Data(offset)
    }

    fn address_of(&mut self, data: Data) {
        self.data_references.push((self.code.len(), data.0));
        self.code.extend_from_slice(&[0, 0]);
    }

    /// `mov ah, imm8`
    fn mov_ah(&mut self, value: u8) {
        self.code.extend_from_slice(&[0xB4, value]);
    }

    /// `mov ax, imm16`
    fn mov_ax(&mut self, value: u16) {
        self.code.push(0xB8);
        self.code.extend_from_slice(&value.to_le_bytes());
    }

    /// `mov cx, imm16`
    fn mov_cx(&mut self, value: u16) {
        self.code.push(0xB9);
        self.code.extend_from_slice(&value.to_le_bytes());
    }

    /// `mov dx, offset data`
    fn mov_dx_address(&mut self, data: Data) {
        self.code.push(0xBA);
        self.address_of(data);
    }

    /// `mov bx, ax`
    fn mov_bx_ax(&mut self) {
        self.code.extend_from_slice(&[0x89, 0xC3]);
    }

    /// `mov [data], ah`
    fn store_ah(&mut self, data: Data) {
        self.code.extend_from_slice(&[0x88, 0x26]);
        self.address_of(data);
    }

    /// `int n`
    fn int(&mut self, vector: u8) {
        self.code.extend_from_slice(&[0xCD, vector]);
    }

    /// Exits with `code` (INT 21h AH=4Ch).
    fn exit(&mut self, code: u8) {
        self.mov_ax(0x4C00 | u16::from(code));
        self.int(0x21);
    }

    /// Exits with `code` if the carry flag is set (DOS's error flag): `jnc` over an exit.
    fn exit_on_carry(&mut self, code: u8) {
        const EXIT_LENGTH: u8 = 5; // mov ax, imm16 (3) + int 21h (2)
        self.code.extend_from_slice(&[0x73, EXIT_LENGTH]);
        let before = self.code.len();
        self.exit(code);
        assert_eq!(self.code.len() - before, usize::from(EXIT_LENGTH));
    }

    /// Creates (or truncates) the file named by `name` (ASCIIZ); its handle ends up in BX.
    fn create_file(&mut self, name: Data, error_exit_code: u8) {
        self.mov_ah(0x3C);
        self.mov_cx(0); // normal attributes
        self.mov_dx_address(name);
        self.int(0x21);
        self.exit_on_carry(error_exit_code);
        self.mov_bx_ax();
    }

    /// Writes `length` bytes of `data` to the handle in BX.
    fn write_file(&mut self, data: Data, length: u16, error_exit_code: u8) {
        self.mov_ah(0x40);
        self.mov_cx(length);
        self.mov_dx_address(data);
        self.int(0x21);
        self.exit_on_carry(error_exit_code);
    }

    /// Closes the handle in BX.
    fn close_file(&mut self) {
        self.mov_ah(0x3E);
        self.int(0x21);
    }

    fn finish(mut self) -> Vec<u8> {
        let data_start = usize::from(COM_ORIGIN) + self.code.len();
        for &(position, offset) in &self.data_references {
            let address = u16::try_from(data_start + offset).expect("a .COM fits in 64 KiB");
            self.code[position..position + 2].copy_from_slice(&address.to_le_bytes());
        }
        self.code.extend_from_slice(&self.data);
        self.code
    }
}

/// Exit codes the programs use when a DOS call fails, so a failure says which call it was.
const CREATE_FAILED: u8 = 0xE1;
const WRITE_FAILED: u8 = 0xE2;

/// Writes "hello" to OUT.TXT and exits with code 7.
fn hello_program() -> Vec<u8> {
    let mut program = ComProgram::new();
    let name = program.data(b"OUT.TXT\0");
    let text = program.data(b"hello");
    program.create_file(name, CREATE_FAILED);
    program.write_file(text, 5, WRITE_FAILED);
    program.close_file();
    program.exit(7);
    program.finish()
}

/// Waits for a key (INT 16h AH=00h), writes its scancode (AH) to KEY.TXT, exits with 0.
fn key_program() -> Vec<u8> {
    let mut program = ComProgram::new();
    let name = program.data(b"KEY.TXT\0");
    let scancode = program.data(&[0]);
    program.mov_ah(0x00);
    program.int(0x16);
    program.store_ah(scancode);
    program.create_file(name, CREATE_FAILED);
    program.write_file(scancode, 1, WRITE_FAILED);
    program.close_file();
    program.exit(0);
    program.finish()
}

/// A fresh, empty folder for one test's DOS drive.
fn scratch_dir(test: &str) -> PathBuf {
    let dir =
        std::env::temp_dir().join(format!("magic-rays-dosbox-x-{test}-{}", std::process::id()));
    // A leftover from an earlier run with the same pid is stale; it may not exist.
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).expect("create the test's folder");
    dir
}

fn put(dir: &Path, name: &str, bytes: &[u8]) {
    std::fs::write(dir.join(name), bytes).expect("write the test program");
}

#[test]
fn hello_program_writes_its_file_and_exit_code() {
    let dir = scratch_dir("hello");
    put(&dir, "HELLO.COM", &hello_program());
    let mut request = Request::new(&dir, "HELLO.COM");
    request.timeout = Duration::from_secs(20);

    let outcome = dosbox_x::run(&request).unwrap_or_else(|error| panic!("{error}"));

    assert_eq!(outcome.exit_code, 7, "console: {}", outcome.stdout);
    assert_eq!(outcome.files_written, vec![PathBuf::from("OUT.TXT")]);
    assert_eq!(
        outcome.files_present,
        vec![PathBuf::from("HELLO.COM"), PathBuf::from("OUT.TXT")]
    );
    assert_eq!(std::fs::read(dir.join("OUT.TXT")).unwrap(), b"hello");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn scheduled_right_arrow_reaches_the_program_as_its_scancode() {
    const RIGHT_ARROW_SCANCODE: u8 = 0x4D; // IBM PC scancode set 1
    let dir = scratch_dir("key");
    let out = dir.join("out");
    put(&dir, "KEY.COM", &key_program());
    let mut request = Request::new(&dir, "KEY.COM");
    request.out_dir = Some(out.clone());
    request.timeout = Duration::from_secs(20);
    request.keys = vec![KeyEvent {
        at_ms: 300,
        key: glfw::RIGHT,
        action: KeyAction::Press,
    }];

    let outcome = dosbox_x::run(&request).unwrap_or_else(|error| panic!("{error}"));

    assert_eq!(outcome.exit_code, 0, "console: {}", outcome.stdout);
    assert_eq!(
        std::fs::read(out.join("KEY.TXT")).unwrap(),
        [RIGHT_ARROW_SCANCODE]
    );
    assert!(
        !dir.join("KEY.TXT").exists(),
        "written files go to out_dir only"
    );
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn a_program_that_never_ends_is_stopped_at_the_timeout() {
    let dir = scratch_dir("hang");
    put(&dir, "KEY.COM", &key_program()); // no key ever comes
    let mut request = Request::new(&dir, "KEY.COM");
    request.backend = Backend::Dosbox; // the faster-booting core keeps this test short
    request.timeout = Duration::from_secs(3);

    let error = dosbox_x::run(&request).expect_err("the program waits for a key forever");

    assert!(error.contains("did not end within"), "{error}");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn key_schedule_lists_events_in_the_runners_syntax() {
    let events = [
        KeyEvent {
            at_ms: 500,
            key: glfw::RIGHT,
            action: KeyAction::Down,
        },
        KeyEvent {
            at_ms: 1500,
            key: glfw::RIGHT,
            action: KeyAction::Up,
        },
        KeyEvent {
            at_ms: 3000,
            key: glfw::ESCAPE,
            action: KeyAction::Press,
        },
    ];
    assert_eq!(
        key_schedule(&events),
        "262:down@500,262:up@1500,256:press@3000"
    );
    assert_eq!(glfw::letter(b'w'), u16::from(b'W'));
}

#[test]
fn mouse_schedule_lists_events_in_the_runners_syntax() {
    let events = [
        MouseEvent {
            at_ms: 400,
            action: MouseAction::Move { dx: 10, dy: -3 },
        },
        MouseEvent {
            at_ms: 900,
            action: MouseAction::Button {
                button: 1,
                pressed: true,
            },
        },
        MouseEvent {
            at_ms: 1200,
            action: MouseAction::Button {
                button: 1,
                pressed: false,
            },
        },
    ];
    assert_eq!(
        mouse_schedule(&events),
        "move:10:-3@400,button:1:down@900,button:1:up@1200"
    );
}

#[test]
fn runner_stdout_splits_into_program_output_and_result() {
    let stdout = "hi there\r\n@@magic-rays-result \
                  {\"exitCode\":7,\"files\":[\"OUT.TXT\",\"SUB/LOG.TXT\"],\"present\":[\"HELLO.COM\",\"OUT.TXT\",\"SUB/LOG.TXT\"],\"screenshot\":null,\"elapsedMs\":9}\n";
    let outcome = parse_runner_stdout(stdout).unwrap();
    assert_eq!(outcome.exit_code, 7);
    assert_eq!(outcome.stdout, "hi there\r\n");
    assert_eq!(
        outcome.files_written,
        vec![
            PathBuf::from("OUT.TXT"),
            ["SUB", "LOG.TXT"].iter().collect()
        ]
    );
    assert_eq!(outcome.files_present.len(), 3);
    assert_eq!(outcome.files_present[0], PathBuf::from("HELLO.COM"));
    assert_eq!(outcome.screenshot, None);
    assert!(parse_runner_stdout("no result here").is_err());
}

#[test]
fn a_request_for_the_sound_passes_its_file_and_the_result_gives_its_rate() {
    let mut request = Request::new("/tmp/x", "GAME.EXE");
    let without = runner_args(&request);
    assert!(!without.iter().any(|arg| arg == "--sound-out"));
    request.sound_out = Some(PathBuf::from("/tmp/x.f32"));
    let args = runner_args(&request);
    let at = args
        .iter()
        .position(|arg| arg == "--sound-out")
        .expect("--sound-out is passed");
    assert_eq!(args[at + 1], "/tmp/x.f32");
    let stdout = "@@magic-rays-result {\"exitCode\":0,\"files\":[],\"present\":[],\
                  \"screenshot\":null,\"elapsedMs\":9,\"soundHz\":48000}\n";
    assert_eq!(parse_runner_stdout(stdout).unwrap().sound_hz, Some(48000));
    let stdout = "@@magic-rays-result {\"exitCode\":0,\"files\":[],\"present\":[],\
                  \"screenshot\":null,\"elapsedMs\":9,\"soundHz\":null}\n";
    assert_eq!(parse_runner_stdout(stdout).unwrap().sound_hz, None);
}
