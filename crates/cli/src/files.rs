//! The files the commands write: whole or not at all, and checked before any work.

use crate::{BadInput, bad_value};

/// Writes `bytes` to `path` whole or not at all: into a temporary file beside it, then renamed
/// over it, so that an error or an interruption never leaves half a file. A target that exists
/// and is not a regular file (a device, a FIFO, `/dev/stdout`) is never replaced: it is written
/// in place, and a failed write (a full device) is an error.
pub(crate) fn write_atomically(path: &std::path::Path, bytes: &[u8]) -> anyhow::Result<()> {
    use std::io::Write;

    use anyhow::Context;
    if std::fs::metadata(path).is_ok_and(|m| !m.is_file() && !m.is_dir()) {
        let mut target = std::fs::OpenOptions::new()
            .write(true)
            .open(path)
            .with_context(|| format!("writing '{}'", path.display()))?;
        return target
            .write_all(bytes)
            .and_then(|()| target.flush())
            .with_context(|| format!("writing '{}'", path.display()));
    }
    let name = path
        .file_name()
        .ok_or_else(|| BadInput(format!("'{}' is not a file name", path.display())))?;
    let mut temp_name = std::ffi::OsString::from(".");
    temp_name.push(name);
    temp_name.push(format!(".{}.tmp", std::process::id()));
    let temp = path.with_file_name(temp_name);
    std::fs::write(&temp, bytes).with_context(|| format!("writing '{}'", path.display()))?;
    std::fs::rename(&temp, path).map_err(|e| {
        let _ = std::fs::remove_file(&temp);
        anyhow::anyhow!("writing '{}': {e}", path.display())
    })
}

/// Refuses, before any work, an output path that is a folder or whose folder does not exist.
pub(crate) fn check_writable(flag: &str, path: &std::path::Path) -> anyhow::Result<()> {
    if path.is_dir() {
        return Err(bad_value(
            flag,
            path.display(),
            "this is a folder: expected a file name",
        ));
    }
    let folder = match path.parent() {
        Some(p) if !p.as_os_str().is_empty() => p,
        _ => std::path::Path::new("."),
    };
    if !folder.is_dir() {
        return Err(bad_value(
            flag,
            path.display(),
            format!("the folder '{}' does not exist", folder.display()),
        ));
    }
    Ok(())
}
