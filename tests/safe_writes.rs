//! Outputs never destroy data: `--out` follows a symlink and replaces its target atomically,
//! writes into a pipe or a device in place (never replacing the node), keeps a replaced file's
//! permissions, refuses a missing directory before any work; every write error is one
//! `brdfnorm:` line and exit 1 (a full device, a full filesystem) or exit 2 (a place the user
//! cannot write to); a closed pipe ends quietly.

use std::fs;
use std::os::unix::fs::{FileTypeExt, PermissionsExt};
use std::path::{Path, PathBuf};
use std::process::{Command, Output, Stdio};

fn brdfnorm(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_brdfnorm"))
        .args(args)
        .output()
        .unwrap()
}

/// A fresh directory of this test's own.
fn scratch(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!(
        "brdfnorm-safe-writes-{}-{name}",
        std::process::id()
    ));
    let _ = fs::remove_dir_all(&d);
    fs::create_dir_all(&d).unwrap();
    d
}

/// The albedo table command of the issue, writing to `out`.
fn table_to(out: &Path) -> Output {
    brdfnorm(&[
        "albedo",
        "phong",
        "--table",
        "--n",
        "1..=2",
        "--angles",
        "2",
        "--format",
        "json",
        "--out",
        out.to_str().unwrap(),
    ])
}

fn is_link(p: &Path) -> bool {
    fs::symlink_metadata(p).unwrap().file_type().is_symlink()
}

fn one_error_line(o: &Output) -> String {
    let err = String::from_utf8_lossy(&o.stderr).into_owned();
    assert_eq!(err.lines().count(), 1, "one line on stderr: {err:?}");
    assert!(err.starts_with("brdfnorm: "), "{err:?}");
    err
}

#[test]
fn a_symlink_stays_a_link_and_its_target_is_replaced() {
    let d = scratch("symlink");
    let real = d.join("real.json");
    fs::write(&real, "old").unwrap();
    let link = d.join("link.json");
    std::os::unix::fs::symlink("real.json", &link).unwrap();
    let o = table_to(&link);
    assert_eq!(o.status.code(), Some(0), "{o:?}");
    assert!(is_link(&link));
    let written = fs::read_to_string(&real).unwrap();
    let v: serde_json::Value = serde_json::from_str(&written).unwrap();
    assert!(v.is_object() || v.is_array(), "{written}");
    // No temporary file is left beside it.
    assert_eq!(fs::read_dir(&d).unwrap().count(), 2);
}

#[test]
fn a_dangling_symlink_creates_its_target() {
    let d = scratch("dangling");
    let link = d.join("link.json");
    std::os::unix::fs::symlink("made.json", &link).unwrap();
    let o = table_to(&link);
    assert_eq!(o.status.code(), Some(0), "{o:?}");
    assert!(is_link(&link));
    assert!(fs::metadata(d.join("made.json")).unwrap().is_file());
}

#[test]
fn a_replaced_file_keeps_its_permissions() {
    let d = scratch("perms");
    let f = d.join("t.json");
    fs::write(&f, "old").unwrap();
    fs::set_permissions(&f, fs::Permissions::from_mode(0o640)).unwrap();
    let o = table_to(&f);
    assert_eq!(o.status.code(), Some(0), "{o:?}");
    assert_eq!(
        fs::metadata(&f).unwrap().permissions().mode() & 0o777,
        0o640
    );
    assert_ne!(fs::read_to_string(&f).unwrap(), "old");
}

#[test]
fn a_named_pipe_is_written_into_not_replaced() {
    let d = scratch("fifo");
    let p = d.join("pipe");
    let made = Command::new("mkfifo").arg(&p).status().unwrap();
    assert!(made.success());
    // The reader, as a shell pipeline would have it: cat copies the pipe into a file.
    let copy = d.join("copy.json");
    let reader = Command::new("sh")
        .arg("-c")
        .arg(format!("cat '{}' > '{}'", p.display(), copy.display()))
        .spawn()
        .unwrap();
    let o = table_to(&p);
    let mut reader = reader;
    // A writer that replaced the pipe never opened it: the reader would wait forever.
    let mut waited = 0;
    while reader.try_wait().unwrap().is_none() && waited < 100 {
        std::thread::sleep(std::time::Duration::from_millis(50));
        waited += 1;
    }
    let finished = reader.try_wait().unwrap().is_some();
    if !finished {
        let _ = reader.kill();
        let _ = reader.wait();
    }
    assert!(
        fs::symlink_metadata(&p).unwrap().file_type().is_fifo(),
        "the pipe was replaced"
    );
    assert!(finished, "nothing was written into the pipe");
    assert_eq!(o.status.code(), Some(0), "{o:?}");
    let v: serde_json::Value = serde_json::from_str(&fs::read_to_string(&copy).unwrap()).unwrap();
    assert!(v.is_object() || v.is_array());
}

#[test]
fn a_device_is_written_into_and_its_error_reported() {
    // A device like /dev/full (it takes no byte: ENOSPC) must give exit 1 and stay a character
    // device. Where the tests may make device nodes (as root), a copy of /dev/full in a scratch
    // directory is used: a writer that replaces the node then destroys only the copy (a broken
    // writer run as root once replaced the system's /dev/full by a regular file). Elsewhere the
    // system's /dev/full is used, which an unprivileged writer cannot replace.
    let d = scratch("device");
    let copy = d.join("full");
    let node = if Command::new("mknod")
        .arg(&copy)
        .args(["c", "1", "7"])
        .status()
        .is_ok_and(|s| s.success())
    {
        copy
    } else {
        PathBuf::from("/dev/full")
    };
    let o = table_to(&node);
    assert!(
        fs::symlink_metadata(&node)
            .unwrap()
            .file_type()
            .is_char_device(),
        "the device was replaced"
    );
    assert_eq!(o.status.code(), Some(1), "{o:?}");
    let err = one_error_line(&o);
    assert!(err.contains(node.to_str().unwrap()), "{err}");
}

#[test]
fn stdout_write_errors_are_reported() {
    let full = fs::OpenOptions::new()
        .write(true)
        .open("/dev/full")
        .unwrap();
    let o = Command::new(env!("CARGO_BIN_EXE_brdfnorm"))
        .args(["factor", "phong", "--n", "3"])
        .stdout(Stdio::from(full))
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(1), "{o:?}");
    let err = one_error_line(&o);
    assert!(err.contains("standard output"), "{err}");
}

#[test]
fn a_closed_pipe_ends_quietly() {
    // `| head -1`: the reader goes away after one line; the writer stops without a word.
    let mut child = Command::new(env!("CARGO_BIN_EXE_brdfnorm"))
        .args([
            "factor",
            "phong",
            "--table",
            "0..=200000",
            "--format",
            "glsl",
        ])
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let mut out = child.stdout.take().unwrap();
    let mut first = [0u8; 64];
    std::io::Read::read_exact(&mut out, &mut first).unwrap();
    drop(out);
    let o = child.wait_with_output().unwrap();
    assert_eq!(o.status.code(), Some(0), "{o:?}");
    assert!(
        o.stderr.is_empty(),
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
}

#[test]
fn a_missing_directory_is_refused_before_any_work() {
    let d = scratch("missing");
    let out = d.join("no/such/dir/t.json");
    let o = table_to(&out);
    assert_eq!(o.status.code(), Some(2), "{o:?}");
    let err = one_error_line(&o);
    assert!(err.contains("no/such/dir"), "{err}");
    assert!(!d.join("no").exists());
}

#[test]
fn a_full_or_read_only_filesystem_loses_nothing() {
    // A small tmpfs, where the tests may mount one (as root in a container): a table larger than
    // the filesystem fails with exit 1 and leaves the old file whole; a read-only one is exit 2.
    let d = scratch("tmpfs");
    let mounted = Command::new("mount")
        .args(["-t", "tmpfs", "-o", "size=16k", "tmpfs"])
        .arg(&d)
        .status()
        .is_ok_and(|s| s.success());
    if !mounted {
        eprintln!("cannot mount a tmpfs here: the full filesystem is tried with /dev/full only");
        return;
    }
    let f = d.join("t.glsl");
    fs::write(&f, "old contents").unwrap();
    let o = brdfnorm(&[
        "albedo",
        "phong",
        "--table",
        "--n",
        "0..=40",
        "--angles",
        "64",
        "--format",
        "json",
        "--out",
        f.to_str().unwrap(),
    ]);
    let remount = Command::new("mount")
        .args(["-o", "remount,ro"])
        .arg(&d)
        .status()
        .unwrap();
    let ro = if remount.success() {
        Some(table_to(&d.join("new.json")))
    } else {
        None
    };
    let kept = fs::read_to_string(&f).unwrap();
    let leftovers = fs::read_dir(&d).unwrap().count();
    let _ = Command::new("umount").arg(&d).status();
    assert_eq!(o.status.code(), Some(1), "{o:?}");
    one_error_line(&o);
    assert_eq!(kept, "old contents");
    assert_eq!(leftovers, 1, "no temporary file left behind");
    if let Some(ro) = ro {
        assert_eq!(ro.status.code(), Some(2), "{ro:?}");
        one_error_line(&ro);
    }
}
