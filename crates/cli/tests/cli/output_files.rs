//! Where the pictures and tables go (issue 12): a target that exists and is not a regular file
//! (a FIFO, a device) is written in place, never replaced; a write that fails (a full device)
//! is an error; a folder is refused before any work.

use crate::common;

use common::handsynth;

const WORKSPACE: [&str; 7] = [
    "workspace",
    "--base-side",
    "1",
    "--links",
    "0.6,0.4",
    "--grasp-radius",
    "0.3",
];

fn scratch(name: &str) -> std::path::PathBuf {
    let dir = std::path::Path::new(env!("CARGO_TARGET_TMPDIR")).join(format!("files-{name}"));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).expect("a scratch folder");
    dir
}

#[cfg(unix)]
#[test]
fn a_fifo_is_written_in_place_not_replaced() {
    use std::os::unix::fs::FileTypeExt;
    let dir = scratch("fifo");
    let fifo = dir.join("picture.svg");
    let made = std::process::Command::new("mkfifo")
        .arg(&fifo)
        .status()
        .expect("mkfifo runs");
    assert!(made.success());
    let reader = {
        let fifo = fifo.clone();
        std::thread::spawn(move || std::fs::read_to_string(fifo).expect("reads the FIFO"))
    };
    let mut args: Vec<&str> = WORKSPACE.to_vec();
    let path = fifo.display().to_string();
    args.extend(["--svg", &path]);
    let out = handsynth(&args);
    assert!(out.status.success(), "{out:?}");
    let svg = reader.join().expect("the reader ends");
    assert!(svg.starts_with("<svg"), "{svg:.80}");
    let kind = std::fs::symlink_metadata(&fifo)
        .expect("still there")
        .file_type();
    assert!(kind.is_fifo(), "the FIFO was replaced by {kind:?}");
    assert_eq!(std::fs::read_dir(&dir).expect("listed").count(), 1);
}

#[cfg(target_os = "linux")]
#[test]
fn a_full_device_is_an_error_and_stays_a_device() {
    use std::os::unix::fs::FileTypeExt;
    let full = std::path::Path::new("/dev/full");
    if !full.exists() {
        return;
    }
    let mut args: Vec<&str> = WORKSPACE.to_vec();
    args.extend(["--svg", "/dev/full"]);
    let out = handsynth(&args);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(1), "{stderr}");
    assert!(stderr.starts_with("error: writing '/dev/full'"), "{stderr}");
    assert_eq!(stderr.lines().count(), 1, "{stderr}");
    let kind = std::fs::symlink_metadata(full)
        .expect("still there")
        .file_type();
    assert!(kind.is_char_device(), "/dev/full is now {kind:?}");
}

#[test]
fn a_folder_is_refused_before_any_work() {
    let dir = scratch("folder");
    let path = dir.display().to_string();
    for flag in ["--svg", "--png"] {
        let mut args: Vec<&str> = WORKSPACE.to_vec();
        args.extend([flag, &path]);
        let out = handsynth(&args);
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{flag}: {stderr}");
        assert!(stderr.contains("this is a folder"), "{flag}: {stderr}");
        assert!(out.stdout.is_empty(), "{flag}: it did the work");
    }
}

#[test]
fn a_long_bad_value_gets_a_short_line() {
    let long = format!("x{}", "9".repeat(100_000));
    let mut args: Vec<&str> = WORKSPACE.to_vec();
    args.extend(["--phi", &long]);
    let out = handsynth(&args);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{stderr:.200}");
    assert!(stderr.len() < 300, "{stderr:.400}");
    assert!(stderr.contains("more characters)"), "{stderr}");
}
