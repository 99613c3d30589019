//! The balance demo as a user runs it (its binary, the default push): the LQR's closed loop is
//! stable, it keeps every foot loaded and the roll at a small fraction of the joint PD's, and
//! both stand again at the pose they started from.

use std::process::Command;

/// The number after `key` on the first line of `section` that has it.
fn number_after(section: &str, key: &str) -> f64 {
    let at = section.find(key).unwrap_or_else(|| panic!("`{key}` in {section}")) + key.len();
    let text: String =
        section[at..].trim_start().chars().take_while(|c| c.is_ascii_digit() || ".-e".contains(*c)).collect();
    text.parse().unwrap_or_else(|_| panic!("a number after `{key}`: {text:?}"))
}

#[test]
fn the_lqr_balances_solo12_better_than_the_joint_pd() {
    let out = Command::new(env!("CARGO_BIN_EXE_balance")).output().expect("the balance demo runs");
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let text = String::from_utf8(out.stdout).unwrap();
    let radius = number_after(&text, "spectral radius");
    assert!(radius < 1.0, "the closed loop is stable: {radius}\n{text}");
    let (lqr, pd) = text.split_at(text.find("joint PD").expect("the PD's section"));
    let lqr = &lqr[lqr.find("LQR:").expect("the LQR's section")..];
    assert!(lqr.contains("every foot stays loaded"), "{text}");
    let (roll_lqr, roll_pd) = (number_after(lqr, "largest roll"), number_after(pd, "largest roll"));
    assert!(roll_lqr < 0.1 * roll_pd, "the LQR holds the roll: {roll_lqr} deg against {roll_pd} deg\n{text}");
    for section in [lqr, pd] {
        let off = number_after(section, "height");
        assert!((off - 0.2159).abs() < 1e-4, "stands again at its height: {off}\n{text}");
    }
}
