// A misspelt frame is one error, at its own string, with its hint; the stub's FRAMES are the
// names given, and its functions take their arguments in order, so that code using the frames
// (the contact functions included) has no follow-on error.
mod robot {
    dyngen_macros::dynamics!("../../../../tests/robots/solo12.urdf", floating_base = true, frames = ["FR_FOOT", "FL_FOTO"]);
}

fn main() {
    let q = [0.0; robot::NQ];
    let poses: [[[f64; 4]; 4]; robot::NFRAMES] = robot::frame_poses(&q);
    assert_eq!((robot::FRAMES.len(), poses.len()), (2, 2));
    let v = [0.0; robot::NV];
    let (_after, _impulses) = robot::impulse_dynamics(&q, &v, &[true; robot::NFRAMES], 0.5);
}
