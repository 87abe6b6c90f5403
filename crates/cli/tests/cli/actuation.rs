//! `workspace --actuated` and hand files' `actuated` keys, end to end (issue 14): the scheme,
//! the singularity loci per working mode in text, JSON and the picture, and every bad
//! actuation refused in one line with exit code 2.

use crate::common;

use common::{REPORT_HAND, handsynth, json};

/// `text` written to a temporary hand file named for `name`; its path.
fn hand_file(name: &str, text: &str) -> String {
    let dir = std::env::temp_dir().join(format!("handsynth-actuation-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    let path = dir.join(format!("{name}.toml"));
    std::fs::write(&path, text).expect("hand file written");
    path.display().to_string()
}

/// Three two-link fingers (the report's hand, written out), each with `actuated` as given
/// (`""`: no key).
fn three_fingers(actuated: [&str; 3]) -> String {
    let fingers = [
        ([0.0, 0.0], [-0.259807621135, -0.15]),
        ([1.0, 0.0], [0.259807621135, -0.15]),
        ([0.5, 0.866025403784], [0.0, 0.3]),
    ];
    fingers
        .iter()
        .zip(actuated)
        .map(|((base, contact), a)| {
            format!(
                "[[finger]]\nbase = [{}, {}]\nlinks = [0.6, 0.4]\ncontact = [{}, {}]\n{a}\n",
                base[0], base[1], contact[0], contact[1]
            )
        })
        .collect()
}

fn workspace(extra: &[&str]) -> Vec<String> {
    let mut args: Vec<String> = ["workspace", "--phi", "20"].map(String::from).to_vec();
    args.extend(REPORT_HAND.map(String::from));
    args.extend(extra.iter().map(|s| s.to_string()));
    args
}

#[test]
fn the_loci_come_one_entry_a_working_mode() {
    let args = workspace(&["--actuated", "elbow"]);
    let args: Vec<&str> = args.iter().map(String::as_str).collect();
    let answer = json(&args);
    let actuation = &answer["actuation"];
    assert_eq!(
        actuation["fingers"],
        serde_json::json!(["elbow", "elbow", "elbow"])
    );
    assert_eq!(actuation["actuators"], 3);
    assert_eq!(actuation["mobility"], 3);
    assert_eq!(actuation["redundant"], false);
    let modes = answer["singularities"].as_array().expect("an array");
    assert_eq!(modes.len(), 8);
    let mut seen: Vec<Vec<i64>> = modes
        .iter()
        .map(|m| {
            m["mode"]
                .as_array()
                .expect("a mode")
                .iter()
                .map(|s| s.as_i64().expect("a sign"))
                .collect()
        })
        .collect();
    seen.sort();
    seen.dedup();
    assert_eq!(seen.len(), 8, "every mode once");
    assert!(seen.iter().flatten().all(|s| *s == 1 || *s == -1));
    // Each curve a polyline of [x, y] points inside the region's box; a finger driven at the
    // elbow pushes along base–contact whatever its mode, so every mode has the same curves.
    let bbox: Vec<f64> = answer["bbox"]
        .as_array()
        .expect("a box")
        .iter()
        .map(|v| v.as_f64().expect("a number"))
        .collect();
    let curves = modes[0]["curves"].as_array().expect("curves");
    assert!(!curves.is_empty());
    for point in curves
        .iter()
        .flat_map(|c| c.as_array().expect("a polyline"))
    {
        let (x, y) = (point[0].as_f64().expect("x"), point[1].as_f64().expect("y"));
        assert!(x >= bbox[0] && x <= bbox[2] && y >= bbox[1] && y <= bbox[3]);
    }
    assert!(modes.iter().all(|m| m["curves"] == modes[0]["curves"]));
    // The conditioning of the pose's mode (elbow a on every finger), L the fingers' length.
    let c = &answer["conditioning"];
    assert_eq!(c["mode"], serde_json::json!([-1, -1, -1]));
    assert_eq!(c["characteristic_length"], 1.0);
    assert_eq!(c["grid"], 200);
    let gci = c["gci"].as_f64().expect("a number");
    assert!(gci > 0.0 && gci < 1.0, "{gci}");
    let (lo, hi) = (
        c["range"][0].as_f64().expect("lo"),
        c["range"][1].as_f64().expect("hi"),
    );
    assert!(0.0 <= lo && lo <= gci && gci <= hi && hi <= 1.0);
    // A longer L weighs rotation more: another index.
    let longer = workspace(&["--actuated", "elbow", "--characteristic-length", "3"]);
    let longer: Vec<&str> = longer.iter().map(String::as_str).collect();
    let other = json(&longer)["conditioning"]["gci"]
        .as_f64()
        .expect("a number");
    assert!(
        other > 0.0 && (other - gci).abs() > 1e-3,
        "{other} against {gci}"
    );
}

#[test]
fn the_text_says_the_scheme_and_each_mode_and_the_picture_draws_one() {
    let svg = std::env::temp_dir().join(format!("handsynth-loci-{}.svg", std::process::id()));
    let svg = svg.display().to_string();
    let args = workspace(&["--actuated", "elbow", "--svg", &svg]);
    let args: Vec<&str> = args.iter().map(String::as_str).collect();
    let out = handsynth(&args);
    assert!(out.status.success(), "{out:?}");
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(
        text.contains("Actuation: elbow, elbow, elbow — 3 actuators for mobility 3"),
        "{text}"
    );
    assert_eq!(text.matches(" curve(s), ").count(), 8, "{text}");
    assert!(
        text.contains("  (+,+,+): ") && text.contains("  (−,−,−): "),
        "{text}"
    );
    let picture = std::fs::read_to_string(&svg).expect("the picture");
    assert!(picture.contains("Type II singular (−,−,−)"));
    // Redundant: said so, and no curves.
    let args = workspace(&["--actuated", "all"]);
    let args: Vec<&str> = args.iter().map(String::as_str).collect();
    let out = handsynth(&args);
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(
        text.contains("6 actuators for mobility 3: redundant"),
        "{text}"
    );
    assert!(!text.contains("curve(s)"), "{text}");
    let answer = json(&args);
    assert_eq!(answer["actuation"]["redundant"], true);
    assert_eq!(answer["singularities"], serde_json::json!([]));
    assert!(answer.get("conditioning").is_none(), "no square Jacobian");
    // Without an actuation, nothing of it.
    let args = workspace(&[]);
    let args: Vec<&str> = args.iter().map(String::as_str).collect();
    let answer = json(&args);
    assert!(answer.get("actuation").is_none() && answer.get("singularities").is_none());
}

#[test]
fn the_singularity_free_part_about_the_pose_has_an_area_bounded_and_drawn() {
    let svg = std::env::temp_dir().join(format!("handsynth-free-{}.svg", std::process::id()));
    let svg = svg.display().to_string();
    let args = workspace(&["--actuated", "base", "--svg", &svg]);
    let args: Vec<&str> = args.iter().map(String::as_str).collect();
    let answer = json(&args);
    let free = &answer["singularity_free"];
    assert_eq!(
        free["mode"], answer["conditioning"]["mode"],
        "the pose's mode"
    );
    let area = free["area"].as_f64().expect("an area");
    let bound = free["error_bound"].as_f64().expect("a bound");
    let whole = free["mode_area"].as_f64().expect("the mode's area");
    let region = answer["area"].as_f64().expect("the region's area");
    assert!(
        0.0 < area && area <= whole + bound,
        "{area} ± {bound} of {whole}"
    );
    assert!(bound < 1e-2 * area, "{area} ± {bound}");
    assert!(
        (whole - region).abs() < 1e-9 * region,
        "no limits: the mode's is the region"
    );
    assert!(free.get("why").is_none());
    let out = handsynth(&args[..args.len() - 2]);
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(
        text.contains("Singularity-free from the pose, mode (−,−,−): area "),
        "{text}"
    );
    let picture = std::fs::read_to_string(&svg).expect("the picture");
    assert!(
        picture.contains("free of them from P") && picture.contains(r#"class="singularity-free""#)
    );
    // The dexterity map under the loci, cut to the region, its scale in the legend.
    assert!(picture.contains("σmin/σmax, 0 to 0.284") && picture.contains("region-clip"));
    // Elbow-driven at φ = 0 the symmetric hand's three lines always meet: no free part.
    let mut args = workspace(&["--actuated", "elbow"]);
    args[2] = "0".to_owned();
    let args: Vec<&str> = args.iter().map(String::as_str).collect();
    let answer = json(&args);
    let free = &answer["singularity_free"];
    assert!(free["area"].is_null(), "{free}");
    assert!(
        free["why"]
            .as_str()
            .expect("why")
            .contains("singular everywhere"),
        "{free}"
    );
    assert!(
        answer["singularities"]
            .as_array()
            .expect("modes")
            .iter()
            .all(|m| m["everywhere"] == true && m["curves"] == serde_json::json!([]))
    );
    let text = String::from_utf8_lossy(&handsynth(&args).stdout).to_string();
    assert!(
        text.contains("singular everywhere at this orientation"),
        "{text}"
    );
}

#[test]
fn a_hand_file_gives_its_actuation_finger_by_finger() {
    let driven = r#"actuated = ["elbow"]"#;
    let file = hand_file("driven", &three_fingers([driven, driven, driven]));
    let answer = json(&["workspace", "--hand", &file, "--phi", "20"]);
    assert_eq!(
        answer["actuation"]["fingers"],
        serde_json::json!(["elbow", "elbow", "elbow"])
    );
    assert_eq!(answer["singularities"].as_array().map(Vec::len), Some(8));
    // The same loci as the flag gives the same hand.
    let plain = hand_file("plain", &three_fingers(["", "", ""]));
    let flagged = json(&[
        "workspace",
        "--hand",
        &plain,
        "--phi",
        "20",
        "--actuated",
        "elbow",
    ]);
    assert_eq!(answer["singularities"], flagged["singularities"]);
}

#[test]
fn bad_actuations_are_refused_in_one_line() {
    let base = r#"actuated = ["base"]"#;
    let cases: Vec<(Vec<String>, Vec<&str>)> = vec![
        (workspace(&["--actuated", "knee"]), vec!["knee", "base"]),
        (
            workspace(&["--characteristic-length", "2"]),
            vec!["--characteristic-length", "--actuated"],
        ),
        (
            workspace(&["--actuated", "base", "--characteristic-length", "0"]),
            vec!["--characteristic-length"],
        ),
        (
            workspace(&["--actuated", "base", "--phi-range", "0..10"]),
            vec!["--phi-range"],
        ),
        (
            vec![
                "workspace".into(),
                "--hand".into(),
                hand_file("both", &three_fingers([base, base, base])),
                "--actuated".into(),
                "elbow".into(),
            ],
            vec!["not both"],
        ),
        (
            vec![
                "workspace".into(),
                "--hand".into(),
                hand_file("two", &three_fingers([base, base, ""])),
            ],
            vec!["2 joint(s)", "mobility 3"],
        ),
        (
            vec![
                "workspace".into(),
                "--hand".into(),
                hand_file(
                    "twice",
                    &three_fingers([base, r#"actuated = ["base", "base"]"#, base]),
                ),
            ],
            vec!["finger 2 actuated names base twice"],
        ),
        (
            vec![
                "workspace".into(),
                "--hand".into(),
                hand_file(
                    "knee",
                    &three_fingers([base, r#"actuated = ["knee"]"#, base]),
                ),
            ],
            vec!["knee"],
        ),
    ];
    for (args, names) in cases {
        let args: Vec<&str> = args.iter().map(String::as_str).collect();
        let out = handsynth(&args);
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{args:?}: {stderr}");
        assert!(out.stdout.is_empty(), "{args:?}");
        assert_eq!(stderr.trim_end().lines().count(), 1, "{args:?}: {stderr}");
        for n in names {
            assert!(stderr.contains(n), "{args:?}: {n:?} not in {stderr}");
        }
    }
}
