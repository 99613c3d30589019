//! The checks every format's data goes through, one wording per fault: a link's mass, centre
//! of mass and inertia tensor, and the chain's length.

use super::Inertial;
use super::inertia::{is_positive_semidefinite, principal_moments, triangle_violation};
use crate::error::{Collector, Diagnostic, Error};

/// The most joints a robot may have: the expression graph keeps a joint set as a 128-bit mask
/// ([`crate::sym::Mask`]).
pub const MAX_JOINTS: usize = 128;

/// A centre of mass farther than this from its link frame (in metres) is taken for a units or
/// frame mistake: an error unless physical consistency is relaxed.
pub const MAX_COM_DISTANCE: f64 = 5.0;

/// Where the parts of one link's inertial data sit in its file (byte offsets).
#[derive(Clone, Copy, Debug)]
pub(crate) struct Places {
    /// The mass.
    pub mass: usize,
    /// The centre of mass.
    pub com: usize,
    /// The inertia tensor.
    pub inertia: usize,
}

/// Whose file the data comes from: the user's own (a TOML file), where a tensor that is
/// indefinite beyond rounding is an error even with the checks relaxed, or someone else's (a
/// URDF), taken as it is: relaxed, every fault of plausibility is a warning there, and the
/// built model's D(q) is still checked for positive definiteness.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Authored {
    Own,
    // Only the URDF reader's: a build without it (a build script's dyngen) has no other.
    #[cfg_attr(not(feature = "urdf"), allow(dead_code))]
    Foreign,
}

/// Checks one link's inertial data (finite values assumed): the mass is not negative, and,
/// unless `strict` is off, the tensor is positive semi-definite, its principal moments obey
/// the triangle inequality and the centre of mass lies within [`MAX_COM_DISTANCE`]. A tensor
/// within rounding of zero is no fault; one indefinite beyond rounding in the user's own file
/// is an error however the checks are set (no body has a negative moment).
pub(crate) fn inertial(cx: &mut Collector<'_>, label: &str, i: &Inertial, at: Places, strict: bool, from: Authored) {
    if i.mass < 0.0 {
        cx.error(at.mass, format!("{label}: `mass` must not be negative, found {}", i.mass));
        return;
    }
    let reach = i.com.iter().map(|c| c * c).sum::<f64>().sqrt();
    if reach > MAX_COM_DISTANCE {
        cx.implausible(
            strict,
            at.com,
            format!(
                "{label}: the centre of mass is {reach} m from the link frame, outside any plausible link (more than {MAX_COM_DISTANCE} m); check the units"
            ),
        );
    }
    let moments = principal_moments(&i.inertia);
    if !is_positive_semidefinite(&moments) {
        // In someone else's file, relaxed, an indefinite tensor (as some exported files have,
        // on placeholder links of a milligram) is taken as written: D's positive definiteness
        // is still checked on the built model.
        let message =
            format!("{label}: the inertia tensor is not positive semi-definite (principal moments {moments:?})");
        if from == Authored::Own {
            cx.error(at.inertia, format!("{message}, which no body has"));
        } else {
            cx.implausible(strict, at.inertia, message);
        }
    } else if let Some(why) = triangle_violation(&moments) {
        cx.implausible(strict, at.inertia, format!("{label}: the inertia tensor is not physically consistent: {why}"));
    }
}

/// The most independent joints a floating base carries: its six velocities and theirs are
/// coordinates, [`MAX_JOINTS`] of them at most (each an expression's dependency bit).
pub const MAX_FLOATING_JOINTS: usize = MAX_JOINTS - 6;

/// On a floating base, checks that the base's six coordinates and the independent joints fit
/// in [`MAX_JOINTS`]. The fault is located at the first joint past the limit when the joints
/// were read from the robot file itself (a TOML file over a URDF names the joint only).
pub fn floating_size(robot: &super::Robot) -> Result<(), Error> {
    if !robot.floating_base {
        return Ok(());
    }
    let independent: Vec<&super::Joint> = robot.joints.iter().filter(|j| j.mimic.is_none()).collect();
    let Some(first) = independent.get(MAX_FLOATING_JOINTS) else {
        return Ok(());
    };
    let message = format!(
        "the robot floats and has {} independent joints, and at most {MAX_FLOATING_JOINTS} are supported on a floating base (its six coordinates and the joints' make at most {MAX_JOINTS}); joint `{}` is the first past the limit",
        independent.len(),
        first.name
    );
    // At parse time `files` holds only what a TOML file refers to.
    let over_urdf = robot.source.ends_with(".toml") && !robot.files.is_empty();
    let mut d = Diagnostic::file(&robot.source, message);
    if !over_urdf {
        d.location = first.location;
    }
    Err(d.into())
}

/// Checks the number of movable joints; `at` is where the first joint past the limit sits.
pub(crate) fn chain_length(cx: &mut Collector<'_>, joints: usize, at: impl FnOnce() -> Option<usize>) {
    let message = || {
        format!(
            "the robot has {joints} movable joints, and at most {MAX_JOINTS} are supported (joint {} is the first past the limit)",
            MAX_JOINTS + 1
        )
    };
    if joints > MAX_JOINTS {
        match at() {
            Some(offset) => cx.error(offset, message()),
            None => cx.file_error(message()),
        }
    }
}
