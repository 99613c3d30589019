//! Synthetic URDF chains for tests that must hold on robots nobody tuned the generator for:
//! long chains with unaligned axes, a prismatic joint every fifth joint, fixed joints
//! mid-chain, rpy joint origins, and rotated inertial frames with products of inertia.
//!
//! `chain_urdf(n)` is deterministic: `tests/robots/chain{12,24,36}.urdf` are its output, and a
//! test checks that the committed files are up to date.

use std::fmt::Write;

/// The axis of joint k (0-based): every third joint has an axis along no frame axis.
fn axis(k: usize) -> &'static str {
    match k % 3 {
        2 => ["0.48 -0.6 0.64", "0 0.6 0.8", "-0.36 0.48 0.8"][(k / 3) % 3],
        0 => "0 0 1",
        _ => "0 1 0",
    }
}

/// A rotation matrix R = Rz(yaw) Ry(pitch) Rx(roll) (URDF's rpy convention).
fn rpy(r: f64, p: f64, y: f64) -> [[f64; 3]; 3] {
    let (cr, sr, cp, sp, cy, sy) = (r.cos(), r.sin(), p.cos(), p.sin(), y.cos(), y.sin());
    [
        [cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
        [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
        [-sp, cp * sr, cp * cr],
    ]
}

/// The inertia tensor of a solid box `dims` of mass `m`, turned by `rot`: physically
/// consistent by construction, with nonzero products of inertia.
fn box_inertia(m: f64, dims: [f64; 3], rot: [[f64; 3]; 3]) -> [[f64; 3]; 3] {
    let [a, b, c] = dims.map(|d| d * d);
    let diag = [m * (b + c) / 12.0, m * (a + c) / 12.0, m * (a + b) / 12.0];
    std::array::from_fn(|i| std::array::from_fn(|j| (0..3).map(|k| rot[i][k] * diag[k] * rot[j][k]).sum()))
}

/// pi/2 to 11 digits, as URDF exporters write it (the UR5's file does): it must snap.
#[allow(clippy::approx_constant)]
const QUARTER_TURN: f64 = 1.57079632679;

/// A number to at most 11 decimals, without trailing zeros or a negative zero.
fn num(v: f64) -> String {
    let s = format!("{v:.11}");
    let s = s.trim_end_matches('0').trim_end_matches('.');
    if s == "-0" { "0".into() } else { s.to_string() }
}

fn link(out: &mut String, name: &str, mass: f64, k: usize) {
    let f = k as f64;
    let dims = [0.06 + 0.01 * (k % 4) as f64, 0.05 + 0.008 * (k % 3) as f64, 0.18 + 0.02 * (k % 5) as f64];
    // The tensor is given in the inertial frame, which is itself turned by rpy.
    let tensor = box_inertia(mass, dims, rpy(0.2 + 0.1 * f, -0.3, 0.15 * f));
    let t = |v: f64| format!("{v:.6e}");
    writeln!(
        out,
        "  <link name=\"{name}\">\n    <inertial>\n      <origin xyz=\"{:.3} {:.3} {:.3}\" rpy=\"{:.3} {:.3} {:.3}\"/>\n      <mass value=\"{mass:.3}\"/>\n      <inertia ixx=\"{}\" ixy=\"{}\" ixz=\"{}\" iyy=\"{}\" iyz=\"{}\" izz=\"{}\"/>\n    </inertial>\n  </link>",
        0.01 * (k % 3) as f64,
        -0.015,
        0.05 + 0.01 * (k % 4) as f64,
        0.1 * (k % 2) as f64,
        0.2,
        (-0.1 * (k % 3) as f64).abs(),
        t(tensor[0][0]),
        t(tensor[0][1]),
        t(tensor[0][2]),
        t(tensor[1][1]),
        t(tensor[1][2]),
        t(tensor[2][2]),
    )
    .unwrap();
}

/// A URDF chain of `n` movable joints from `base` to `link{n}`: revolute joints about the
/// axes of [`axis`], a prismatic joint at every fifth, and a fixed joint with a massive
/// bracket after every seventh. Masses fall from 6 kg towards the tip.
pub fn chain_urdf(n: usize) -> String {
    let mut out = format!(
        "<?xml version=\"1.0\"?>\n<!-- A synthetic {n}-joint chain made by dyngen-tests' chain_urdf({n}); regenerate, do not edit. -->\n<robot name=\"chain{n}\">\n  <link name=\"base\"/>\n"
    );
    let mut parent = "base".to_string();
    for k in 0..n {
        let f = k as f64;
        let child = format!("link{}", k + 1);
        let mass = 6.0 * 0.93f64.powi(k as i32) + 0.2;
        link(&mut out, &child, mass, k);
        let prismatic = k % 5 == 4;
        let kind = if prismatic { "prismatic" } else { "revolute" };
        let limit = if prismatic { "lower=\"-0.2\" upper=\"0.4\"" } else { "lower=\"-2.8\" upper=\"2.8\"" };
        writeln!(
            out,
            "  <joint name=\"j{}\" type=\"{kind}\">\n    <parent link=\"{parent}\"/>\n    <child link=\"{child}\"/>\n    <origin xyz=\"{:.3} {:.3} {:.3}\" rpy=\"{} {} {}\"/>\n    <axis xyz=\"{}\"/>\n    <limit {limit} effort=\"100\" velocity=\"2\"/>\n    <dynamics damping=\"{:.3}\" friction=\"{:.3}\"/>\n  </joint>",
            k + 1,
            0.02 * (k % 3) as f64,
            0.03 - 0.01 * (k % 2) as f64,
            0.12 + 0.01 * (k % 4) as f64,
            num(if k % 4 == 1 { QUARTER_TURN } else { 0.1 * (k % 3) as f64 }),
            num(0.05 * (f * 0.7).sin()),
            num(if k % 4 == 3 { -QUARTER_TURN } else { 0.0 }),
            axis(k),
            0.05 + 0.01 * (k % 3) as f64,
            0.1 * (k % 2) as f64,
        )
        .unwrap();
        parent = child;
        if k % 7 == 6 && k + 1 < n {
            // A fixed bracket mid-chain: its mass merges into the link before it.
            let bracket = format!("bracket{}", k + 1);
            link(&mut out, &bracket, 0.4, k + 11);
            writeln!(
                out,
                "  <joint name=\"fix{}\" type=\"fixed\">\n    <parent link=\"{parent}\"/>\n    <child link=\"{bracket}\"/>\n    <origin xyz=\"0 0 0.05\" rpy=\"0 0.3 0\"/>\n  </joint>",
                k + 1
            )
            .unwrap();
            parent = bracket;
        }
    }
    out.push_str("</robot>\n");
    out
}

/// One joint of a synthetic tree: its name, the link it hangs from, revolute or prismatic,
/// and whether a fixed bracket with mass sits between it and its parent link.
struct Branch {
    name: &'static str,
    parent: &'static str,
    prismatic: bool,
    bracket: bool,
}

/// A synthetic kinematic tree: a two-joint trunk on the base, and on its second link a left
/// arm (with a prismatic joint, a fixed bracket mid-branch and a two-joint finger branching off
/// its second link: a branch off a branch), a right arm, and a second root joint carrying a
/// short arm of its own. Joints are written out of order and named so that name order (the
/// order dyngen numbers them in) differs from the file's. Axes, origins and inertial frames
/// are unaligned as in [`chain_urdf`].
pub fn tree_urdf() -> String {
    const BRANCHES: [Branch; 14] = [
        Branch { name: "r_arm1", parent: "trunk2", prismatic: false, bracket: false },
        Branch { name: "trunk1", parent: "base", prismatic: false, bracket: false },
        Branch { name: "l_arm2", parent: "l_arm1", prismatic: true, bracket: false },
        Branch { name: "trunk2", parent: "trunk1", prismatic: false, bracket: false },
        Branch { name: "l_arm1", parent: "trunk2", prismatic: false, bracket: false },
        Branch { name: "l_arm3", parent: "l_arm2", prismatic: false, bracket: true },
        Branch { name: "l_finger_b", parent: "l_finger_a", prismatic: false, bracket: false },
        Branch { name: "l_finger_a", parent: "l_arm2", prismatic: false, bracket: false },
        Branch { name: "r_arm2", parent: "r_arm1", prismatic: false, bracket: true },
        Branch { name: "r_arm3", parent: "r_arm2", prismatic: false, bracket: false },
        Branch { name: "aux1", parent: "base", prismatic: true, bracket: false },
        Branch { name: "aux2", parent: "aux1", prismatic: false, bracket: false },
        Branch { name: "l_arm4", parent: "l_arm3", prismatic: false, bracket: false },
        Branch { name: "r_wrist", parent: "r_arm3", prismatic: false, bracket: false },
    ];
    let mut out = String::from(
        "<?xml version=\"1.0\"?>\n<!-- A synthetic 14-joint tree made by dyngen-tests' tree_urdf(); regenerate, do not edit. -->\n<robot name=\"tree14\">\n  <link name=\"base\"/>\n",
    );
    for (k, b) in BRANCHES.iter().enumerate() {
        let f = k as f64;
        let mass = 3.0 * 0.9f64.powi(k as i32) + 0.3;
        link(&mut out, b.name, mass, k);
        let mut parent = b.parent.to_string();
        if b.bracket {
            let bracket = format!("{}_bracket", b.name);
            link(&mut out, &bracket, 0.35, k + 7);
            writeln!(
                out,
                "  <joint name=\"{}_fix\" type=\"fixed\">\n    <parent link=\"{parent}\"/>\n    <child link=\"{bracket}\"/>\n    <origin xyz=\"0.01 0 0.06\" rpy=\"0.2 -0.4 0.1\"/>\n  </joint>",
                b.name
            )
            .unwrap();
            parent = bracket;
        }
        let kind = if b.prismatic { "prismatic" } else { "revolute" };
        let limit = if b.prismatic { "lower=\"-0.1\" upper=\"0.3\"" } else { "lower=\"-2.5\" upper=\"2.5\"" };
        writeln!(
            out,
            "  <joint name=\"{}\" type=\"{kind}\">\n    <parent link=\"{parent}\"/>\n    <child link=\"{}\"/>\n    <origin xyz=\"{:.3} {:.3} {:.3}\" rpy=\"{} {} {}\"/>\n    <axis xyz=\"{}\"/>\n    <limit {limit} effort=\"50\" velocity=\"2\"/>\n    <dynamics damping=\"{:.3}\" friction=\"{:.3}\"/>\n  </joint>",
            b.name,
            b.name,
            0.03 * ((k % 3) as f64 - 1.0),
            0.04 - 0.02 * (k % 2) as f64,
            0.1 + 0.015 * (k % 4) as f64,
            num(if k % 4 == 1 { QUARTER_TURN } else { 0.15 * (k % 3) as f64 }),
            num(0.07 * (f * 0.9).sin()),
            num(if k % 4 == 3 { -QUARTER_TURN } else { 0.05 * f }),
            axis(k),
            0.04 + 0.01 * (k % 3) as f64,
            0.05 * (k % 2) as f64,
        )
        .unwrap();
    }
    out.push_str("</robot>\n");
    out
}
