//! What the command-line tests share: running the binary in a folder, the
//! small scene they render, and reading what it wrote.

// Each test binary uses its own part of these.
#![allow(dead_code)]

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

/// A sphere on a floor, one sample, one bounce: renders in milliseconds.
pub const SMALL_SCENE: &str = "\
A 0.2 255,255,255
C 0,0,-5 0,0,1 60 1 1
L -3,3,-3 0.8 255,255,255
sp 0,0,0 2 255,0,0
pl 0,-1,0 0,1,0 200,200,200
";

/// Runs `minirt ARGS` in `dir`, without a display.
pub fn minirt(args: &[&str], dir: &Path) -> Output {
    Command::new(env!("CARGO_BIN_EXE_minirt"))
        .args(args)
        .current_dir(dir)
        // Tests never open windows, whatever the machine running them has.
        .env_remove("DISPLAY")
        .env_remove("WAYLAND_DISPLAY")
        .output()
        .expect("the binary runs")
}

/// Writes `text` to `dir/name`.
pub fn write_scene(dir: &Path, name: &str, text: &str) -> PathBuf {
    let path = dir.join(name);
    std::fs::write(&path, text).expect("scene written");
    path
}

/// The run's stderr as text.
pub fn stderr(output: &Output) -> String {
    String::from_utf8_lossy(&output.stderr).into_owned()
}

/// The run's stdout as text.
pub fn stdout(output: &Output) -> String {
    String::from_utf8_lossy(&output.stdout).into_owned()
}

/// Files in `dir` other than the scenes the test wrote.
pub fn outputs_in(dir: &Path) -> Vec<String> {
    let mut names: Vec<String> = std::fs::read_dir(dir)
        .expect("dir readable")
        .map(|e| e.expect("entry").file_name().to_string_lossy().into_owned())
        .filter(|n| !n.ends_with(".rt"))
        .collect();
    names.sort();
    names
}

/// The width and height of the PNG at `path`.
pub fn png_size(path: &Path) -> (u32, u32) {
    let bytes = std::fs::read(path).expect("png exists");
    assert_eq!(&bytes[..8], b"\x89PNG\r\n\x1a\n", "PNG signature");
    let width = u32::from_be_bytes(bytes[16..20].try_into().expect("4 bytes"));
    let height = u32::from_be_bytes(bytes[20..24].try_into().expect("4 bytes"));
    (width, height)
}
