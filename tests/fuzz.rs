//! The fuzz campaign's fixed slice (`sphysics fuzz --inputs 1000 --seed 1` runs the same):
//! a thousand structured mutations of real legacy inputs, each read (and the run inputs run for
//! three steps), with no panic, no input over the time limit and every refusal located.

#[test]
fn a_thousand_mutated_inputs_end_in_a_value_or_a_located_error() {
    let work = std::env::temp_dir().join(format!("sphysics_fuzz_test_{}", std::process::id()));
    let r =
        sphysics::app::fuzz::campaign(1, 1000, std::time::Duration::from_secs(20), &work).unwrap();
    let _ = std::fs::remove_dir_all(&work);
    let report = r.lines().join("\n");
    assert_eq!(r.inputs, 1000, "{report}");
    assert_eq!(r.panics, 0, "{report}");
    assert_eq!(r.hangs, 0, "{report}");
    assert_eq!(r.unlocated, 0, "{report}");
    // The mutations reach both sides: some inputs are still accepted, most are refused.
    assert!(r.accepted > 50 && r.located > 300, "{report}");
}
