// A surface contact that is not one of the frames is one error, at its own string, naming the
// frames there are; the stub's CONTACT_ROWS is then 6, as the module's would be, so that code
// reading the forces' torques has no follow-on error.
mod robot {
    dyngen_macros::dynamics!(
        "../../../../tests/robots/solo12.urdf",
        floating_base = true,
        frames = ["FR_FOOT", "FL_FOOT"],
        surface_contacts = ["FR_FOOT", "HL_FOOT"]
    );
}

fn main() {
    let q = [0.0; robot::NQ];
    let v = [0.0; robot::NV];
    let (_qdd, forces) = robot::contact_dynamics(&q, &v, &v, &[true; robot::NFRAMES]);
    let _torque: [f64; 3] = [forces[0][3], forces[0][4], forces[0][5]];
    assert_eq!(robot::CONTACT_ROWS, 6);
}
