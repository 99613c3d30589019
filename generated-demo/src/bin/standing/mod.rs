//! What the two solo12 demos share (`quadruped` and `balance`): the robot's module, its
//! standing pose, and the gravity compensation that the feet make consistent.

use nalgebra::{DMatrix, DVector, Quaternion, UnitQuaternion};

/// solo12 on Pinocchio's free flyer, its four feet the frames, with the contact derivatives
/// (which `balance` computes its LQR from).
#[allow(dead_code)]
pub mod solo {
    dyngen_macros::dynamics!(
        "../tests/robots/solo12.urdf",
        floating_base = true,
        contact_derivatives = true,
        identification = false,
        frames = ["FL_FOOT", "FR_FOOT", "HL_FOOT", "HR_FOOT"]
    );
}

pub const NQ: usize = solo::NQ;
pub const NV: usize = solo::NV;
pub const FEET: usize = solo::NFRAMES;

/// The standing posture: hips and knees bent, front knees back, hind knees forward.
pub const POSTURE: [f64; solo::NJ] = [0.1, 0.8, -1.6, -0.1, 0.8, -1.6, 0.1, -0.8, 1.6, -0.1, -0.8, 1.6];

/// q at the posture, the base level and as high as makes the feet touch z = 0.
pub fn standing() -> [f64; NQ] {
    let mut q = [0.0; NQ];
    q[6] = 1.0;
    q[7..].copy_from_slice(&POSTURE);
    let feet = solo::frame_poses(&q);
    q[2] = -feet.iter().map(|t| t[2][3]).sum::<f64>() / FEET as f64;
    q
}

/// The joint torques that hold the posture against gravity with the feet carrying the base:
/// `J_b^T f = g_b` for the feet's forces f (least norm), then `tau_j = g_j - J_j^T f`; and f.
pub fn compensation(q: &[f64; NQ]) -> ([f64; NV], DVector<f64>) {
    let g = solo::gravity(q);
    let jacobians = solo::frame_jacobians(q);
    // J^T: NV x 3 FEET, the linear rows of each foot's Jacobian as columns.
    let jt = DMatrix::from_fn(NV, 3 * FEET, |i, m| jacobians[m / 3][m % 3][i]);
    let base = jt.rows(0, 6).into_owned();
    let f = base.pseudo_inverse(1e-12).expect("the feet carry the base") * DVector::from_row_slice(&g[..6]);
    let joints = DVector::from_row_slice(&g) - &jt * &f;
    (std::array::from_fn(|k| if k < 6 { 0.0 } else { joints[k] }), f)
}

/// The base's orientation (base to world), from q's quaternion `[qx, qy, qz, qw]`.
pub fn orientation(q: &[f64; NQ]) -> UnitQuaternion<f64> {
    UnitQuaternion::from_quaternion(Quaternion::new(q[6], q[3], q[4], q[5]))
}
