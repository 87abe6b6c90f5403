//! Every `$ handsynth …` example in README.md is real: this test runs each one and compares
//! its output with what the README shows. `UPDATE_README=1 cargo test -p handsynth-cli --test
//! cli readme::` rewrites the outputs from a fresh run instead (then read the diff).

use std::path::PathBuf;

use assert_cmd::Command;

fn readme_path() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../README.md")
}

/// One console block: where its output lines start and end in the file, and the command.
struct Example {
    args: Vec<String>,
    output_start: usize,
    output_end: usize,
}

fn examples(lines: &[&str]) -> Vec<Example> {
    let mut out = Vec::new();
    let mut i = 0;
    while i < lines.len() {
        if lines[i].trim() == "```console" {
            let command = lines.get(i + 1).copied().unwrap_or_default();
            let args = command
                .strip_prefix("$ handsynth")
                .unwrap_or_else(|| {
                    panic!("line {}: a console block starts with `$ handsynth`", i + 2)
                })
                .split_whitespace()
                .map(str::to_owned)
                .collect();
            let output_start = i + 2;
            let mut end = output_start;
            while end < lines.len() && lines[end].trim() != "```" {
                end += 1;
            }
            out.push(Example {
                args,
                output_start,
                output_end: end,
            });
            i = end;
        }
        i += 1;
    }
    out
}

fn run(args: &[String]) -> String {
    // From the repository's root, as a reader of the README runs them (`examples/…`).
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../..");
    let output = Command::cargo_bin("handsynth")
        .expect("the binary is built")
        .current_dir(root)
        .args(args)
        .output()
        .expect("the binary runs");
    remove_written(args);
    assert!(
        output.status.success(),
        "handsynth {args:?} failed: {output:?}"
    );
    String::from_utf8(output.stdout).expect("UTF-8 output")
}

/// Removes what an example wrote under `/tmp` (`--out DIR`, `--csv`/`--svg`/`--png FILE`), so
/// that the test leaves nothing behind.
fn remove_written(args: &[String]) {
    for pair in args.windows(2) {
        let (flag, path) = (pair[0].as_str(), std::path::Path::new(&pair[1]));
        if !path.starts_with("/tmp/") {
            continue;
        }
        match flag {
            "--out" => {
                // (A folder for `report`, a file for `export`.)
                let _ = std::fs::remove_dir_all(path).or_else(|_| std::fs::remove_file(path));
            }
            "--csv" | "--svg" | "--png" => {
                let _ = std::fs::remove_file(path);
            }
            _ => {}
        }
    }
}

#[test]
fn readme_examples_are_real_output() {
    let path = readme_path();
    let text = std::fs::read_to_string(&path).expect("README.md is readable");
    let lines: Vec<&str> = text.lines().collect();
    let examples = examples(&lines);
    assert!(
        examples.len() >= 5,
        "README.md shows at least one example per command"
    );

    if std::env::var_os("UPDATE_README").is_some() {
        let mut updated: Vec<String> = Vec::new();
        let mut copied = 0;
        for e in &examples {
            updated.extend(
                lines[copied..e.output_start]
                    .iter()
                    .map(|l| (*l).to_owned()),
            );
            updated.extend(run(&e.args).lines().map(str::to_owned));
            copied = e.output_end;
        }
        updated.extend(lines[copied..].iter().map(|l| (*l).to_owned()));
        std::fs::write(&path, updated.join("\n") + "\n").expect("README.md is writable");
        return;
    }

    for e in &examples {
        let shown = lines[e.output_start..e.output_end].join("\n");
        let actual = run(&e.args);
        assert_eq!(
            shown,
            actual.trim_end_matches('\n'),
            "README example `handsynth {}` is not what the command prints; \
             run UPDATE_README=1 cargo test -p handsynth-cli --test cli readme::",
            e.args.join(" ")
        );
    }
}
