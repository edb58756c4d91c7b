//! Every way a trajectory script can be wrong gets a message naming its line and the column of
//! the word at fault (columns counted here by hand from the script text).

use swath_plan::plan_from_script;

const HEAD: &str = "convention kuka\nspeed 80\ntool scanner 0,0,100,0,0,0\n";
const LINE: &str = "line 500,-75,400,0,180,0 500,75,400";
const SPH_C: &str = "spherical 800,0,190 radius 380";
const THETA: &str = "theta -20..20 step 40 sweep 150 profiles 1500";
const ARC: &str = "arc 600,0,400,0,180,0 500,100,400 400,0,400";

fn check(script: &str, line: usize, column: usize, fragment: &str) {
    let err = plan_from_script(script).expect_err(script);
    let text = err.to_string();
    let prefix = format!("line {line}, column {column}: ");
    assert!(text.starts_with(&prefix), "{script:?}\n  gave: {text}\n  want: {prefix}…");
    assert!(text.contains(fragment), "{script:?}\n  gave: {text}\n  want: …{fragment}…");
}

#[test]
fn the_convention_comes_first_once_and_must_be_known() {
    check("speed 100\n", 1, 1, "the first command must be `convention NAME` (kuka, fanuc, abb, ur, urdf, matrix)");
    check("# a comment\n\nconvention kukka\n", 3, 12, "unknown convention 'kukka'");
    check("convention kuka\nconvention abb\n", 2, 1, "already kuka");
    check("convention kuka extra\n", 1, 17, "unexpected 'extra'");
    check("convention\n", 1, 1, "expected `convention NAME`");
}

#[test]
fn speed_and_tool_are_checked() {
    check("convention kuka\nspeed\n", 2, 1, "expected `speed V (mm/s)`");
    check("convention kuka\nspeed fast\n", 2, 7, "'fast' is not a finite number");
    check("convention kuka\nspeed -5\n", 2, 7, "must be > 0");
    check("convention kuka\nspeed nan\n", 2, 7, "not a finite number");
    check("convention kuka\ntool scanner\n", 2, 1, "expected `tool NAME FRAME [mass KG]`");
    check(
        "convention kuka\ntool scanner 0,0,100,0,0\n",
        2,
        14,
        "expected a kuka pose X,Y,Z,A,B,C (mm, mm, mm, deg, deg, deg), got 5 values",
    );
    check("convention kuka\ntool scanner 0,0,100,0,0,0 mass 0\n", 2, 33, "must be > 0");
    check("convention kuka\ntool scanner 0,0,100,0,0,0 weight 2\n", 2, 28, "unexpected 'weight': expected `mass`");
    check(&format!("{HEAD}foo 1 2\n"), 4, 1, "unknown command 'foo'");
}

#[test]
fn a_motion_needs_a_speed_and_a_tool_first() {
    check(&format!("convention kuka\ntool s 0,0,0,0,0,0\n{LINE} profiles 3\n"), 3, 1, "no `speed V` (mm/s) before this motion");
    check(&format!("convention kuka\nspeed 10\n{LINE} profiles 3\n"), 3, 1, "no `tool NAME FRAME` before this motion");
    check(HEAD, 3, 1, "the script has no motion");
}

#[test]
fn line_errors_point_at_their_word() {
    check(&format!("{HEAD}line 500,-75,400,0,180,0\n"), 4, 1, "expected `line FROM TO profiles N`");
    check(&format!("{HEAD}line 500,-7x,400,0,180,0 500,75,400 profiles 300\n"), 4, 10, "'-7x' is not a finite number");
    check(&format!("{HEAD}line 500,-75,400,0,180 500,75,400 profiles 300\n"), 4, 6, "expected a kuka pose");
    check(&format!("{HEAD}line 500,-75,400,0,180,0 500,-75,400 profiles 300\n"), 4, 26, "TO is where FROM is");
    check(&format!("{HEAD}line 500,-75,400,0,180,0 500,75,400,90,180,0 profiles 300\n"), 4, 26, "TO's orientation is 90.000° from FROM's");
    check(&format!("{HEAD}line 500,-75,400,0,180,30 500,75,400 profiles 300\n"), 4, 6, "30.000° off perpendicular to the motion");
    check(&format!("{HEAD}{LINE}\n"), 4, 1, "`line` needs `profiles`");
    check(&format!("{HEAD}{LINE} profiles 0\n"), 4, 46, "profiles must be at least 1");
    check(&format!("{HEAD}{LINE} profiles 3.5\n"), 4, 46, "expected a whole number");
    check(&format!("{HEAD}{LINE} profiles step -1\n"), 4, 51, "must be > 0");
    check(&format!("{HEAD}{LINE} profiles 300 profiles 2\n"), 4, 50, "`profiles` is given twice");
    check(&format!("{HEAD}{LINE} profiles\n"), 4, 37, "`profiles` needs a value");
    check(&format!("{HEAD}{LINE} profiles 300 speed 3\n"), 4, 50, "unexpected 'speed': expected `profiles`");
}

#[test]
fn arc_errors_point_at_their_word() {
    check(&format!("{HEAD}arc 500,-75,400,0,180,0 500,0,400 500,75,400 profiles 10\n"), 4, 25, "on one line");
    check(&format!("{HEAD}arc 600,0,400,0,0,-90 500,100,400 400,0,400 profiles 10\n"), 4, 5, "90.000° off perpendicular to the arc at P1");
    check(
        &format!("{HEAD}arc 600,0,400,0,180,0 500,100,400 400,0,400,0,180,0 profiles 10\n"),
        4,
        35,
        "180.000° from P1's turned with the arc",
    );
    check(&format!("{HEAD}{ARC} profiles 10 segments 0\n"), 4, 66, "segments must be at least 1");
    check(&format!("{HEAD}arc 600,0,400,0,180,0 500,100,400\n"), 4, 1, "expected `arc P1 P2 P3 profiles N`");
    // P3 with the orientation the arc carries there (turned 180° about base z) is accepted.
    let ok = plan_from_script(&format!("{HEAD}arc 600,0,400,0,180,0 500,100,400 400,0,400,180,180,0 profiles 10\n")).expect("carried");
    assert_eq!(ok.targets.iter().map(|t| t.profiles).sum::<u64>(), 10);
}

#[test]
fn spherical_errors_point_at_their_word() {
    check(&format!("{HEAD}spherical 800,0,190 phi -40..40 count 3 {THETA}\n"), 4, 1, "`spherical` needs `radius` (mm)");
    check(&format!("{HEAD}spherical 800,0,190 radius 0\n"), 4, 28, "radius (mm) must be > 0");
    check(&format!("{HEAD}{SPH_C} phi -40..40 {THETA}\n"), 4, 44, "phi -40..40 must be followed by `count N` or `step S`, got 'theta'");
    check(&format!("{HEAD}{SPH_C} phi -40..40 step 30 {THETA}\n"), 4, 49, "phi -40..40 is not a whole number of 30° steps");
    check(&format!("{HEAD}{SPH_C} phi 40..-40 count 3 {THETA}\n"), 4, 36, "runs backwards");
    check(&format!("{HEAD}{SPH_C} phi -40..40 count 1 {THETA}\n"), 4, 50, "phi count 1 needs a range of one value");
    check(&format!("{HEAD}{SPH_C} phi -40:40 count 3 {THETA}\n"), 4, 36, "phi: expected a range A..B (deg)");
    check(&format!("{HEAD}{SPH_C} phi -40..4o count 3 {THETA}\n"), 4, 41, "'4o' is not a finite number");
    check(&format!("{HEAD}spherical 800,0,190,0,0,0 radius 380\n"), 4, 11, "expected a position X,Y,Z (mm), got 6 values");
    check(&format!("{HEAD}{SPH_C} phi -40..40 count 3 sweep 150 profiles 1500\n"), 4, 1, "`spherical` needs `theta`");
    check(&format!("{HEAD}{SPH_C} phi -40..40 count\n"), 4, 32, "`phi` needs a value");
}
