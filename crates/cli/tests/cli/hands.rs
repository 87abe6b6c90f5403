//! The catalogue of real hands end to end: `hands`, and `mobility --model` for every hand in
//! it, against the counts its joints and couplings give by hand.

use crate::common;

use common::{handsynth, json};

#[test]
fn every_catalogued_hand_has_sources_and_answers_mobility_model() {
    let list = json(&["hands"]);
    let hands = list["hands"].as_array().expect("a list");
    assert_eq!(hands.len(), 8, "{list}");
    for h in hands {
        let name = h["name"].as_str().expect("a name");
        assert!(
            !h["source"].as_str().expect("a source").is_empty(),
            "{name}"
        );
        for fact in ["fingers", "joints", "couplings", "actuators", "contact"] {
            let status = h["status"][fact].as_str().expect("a status");
            assert!(
                [
                    "confirmed",
                    "secondary",
                    "unconfirmed",
                    "inferred",
                    "choice"
                ]
                .contains(&status),
                "{name}: {fact} {status}"
            );
        }
        // Grübler by hand: 6 + ΣN − 3n (point contacts with friction), less one a rigid coupling.
        let joints: Vec<i64> = h["fingers"]
            .as_array()
            .expect("fingers")
            .iter()
            .map(|f| f["joints"].as_i64().expect("joints"))
            .collect();
        let rigid = h["couplings"]
            .as_array()
            .expect("couplings")
            .iter()
            .filter(|c| c["kind"] == "rigid")
            .count() as i64;
        let f = 6 + joints.iter().sum::<i64>() - 3 * joints.len() as i64;
        assert_eq!(h["mobility"], f, "{name}");
        assert_eq!(h["coupled_mobility"], f - rigid, "{name}");

        let answer = json(&["mobility", "--model", name]);
        assert_eq!(answer["mobility"], f, "{name}");
        assert_eq!(answer["joints"], serde_json::json!(joints), "{name}");
        assert_eq!(
            answer["model"], *h,
            "{name}: the model is the catalogue's row"
        );
        assert_eq!(answer["admissible"], h["admissible"], "{name}");
    }
}

#[test]
fn the_generic_check_takes_the_couplings_as_rate_constraints() {
    // The Barrett hand: F = 5 with every joint; its spread and three TorqueSwitches leave 1.
    let answer = json(&["mobility", "--model", "barrett-bh8", "--generic"]);
    let generic = &answer["generic"];
    assert_eq!(
        (answer["mobility"].as_i64(), generic["grubler"].as_i64()),
        (Some(5), Some(1))
    );
    assert_eq!(
        (generic["total"].as_i64(), generic["object"].as_i64()),
        (Some(1), Some(1))
    );
    assert_eq!(generic["agrees"], true);
    // Without couplings the same joints give the whole 5.
    let free = json(&[
        "mobility",
        "--joints",
        "3,3,2",
        "--contact",
        "point-friction",
        "--generic",
    ]);
    assert_eq!(free["generic"]["total"].as_i64(), Some(5));
}

#[test]
fn a_model_is_refused_clearly() {
    for (args, says) in [
        (
            &["mobility", "--model", "hand-of-god"][..],
            "invalid value 'hand-of-god' for '--model': not a catalogued hand: expected one of stanford-jpl,",
        ),
        (
            &["mobility", "--model", "leap", "--joints", "3"][..],
            "the argument '--model' cannot be used with '--joints'",
        ),
        (
            &["mobility", "--model", "leap", "--planar"][..],
            "invalid value 'leap' for '--model': a catalogued hand is spatial: not with --planar",
        ),
    ] {
        let out = handsynth(args);
        let stderr = String::from_utf8(out.stderr).expect("utf-8");
        assert_eq!(out.status.code(), Some(2), "{args:?}: {stderr}");
        assert!(
            stderr.starts_with(&format!("error: {says}")),
            "{args:?}: {stderr}"
        );
        assert_eq!(stderr.lines().count(), 1, "{stderr}");
    }
}
