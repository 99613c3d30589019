//! The attributes of the MJCF elements the reader reads: each element's whole list in MuJoCo's
//! schema (`known`), and the ones that change these equations (`read`). An attribute outside
//! the schema one or two edits from a read one is a typo that would otherwise be passed over
//! silently (`dampnig` reading as no damping): an error with a hint, as MuJoCo refuses it.

/// `(element, known, read)`.
const TABLE: &[(&str, &[&str], &[&str])] = &[
    (
        "body",
        &[
            "name",
            "childclass",
            "pos",
            "quat",
            "mocap",
            "axisangle",
            "xyaxes",
            "zaxis",
            "euler",
            "gravcomp",
            "user",
            "sleep",
        ],
        &["name", "childclass", "pos", "quat", "mocap", "axisangle", "xyaxes", "zaxis", "euler", "gravcomp"],
    ),
    (
        "joint",
        &[
            "name",
            "class",
            "type",
            "group",
            "pos",
            "axis",
            "springdamper",
            "solreflimit",
            "solimplimit",
            "solreffriction",
            "solimpfriction",
            "stiffness",
            "range",
            "limited",
            "actuatorfrclimited",
            "actuatorfrcrange",
            "actuatorgravcomp",
            "margin",
            "ref",
            "springref",
            "armature",
            "damping",
            "frictionloss",
            "user",
        ],
        &[
            "name",
            "class",
            "type",
            "pos",
            "axis",
            "stiffness",
            "range",
            "limited",
            "ref",
            "springref",
            "armature",
            "damping",
            "frictionloss",
        ],
    ),
    ("freejoint", &["name", "group", "align"], &["name"]),
    (
        "geom",
        &[
            "name",
            "class",
            "type",
            "contype",
            "conaffinity",
            "condim",
            "group",
            "priority",
            "size",
            "material",
            "rgba",
            "friction",
            "mass",
            "density",
            "shellinertia",
            "solmix",
            "solref",
            "solimp",
            "margin",
            "gap",
            "fromto",
            "pos",
            "quat",
            "axisangle",
            "xyaxes",
            "zaxis",
            "euler",
            "hfield",
            "mesh",
            "fitscale",
            "fluidshape",
            "fluidcoef",
            "user",
        ],
        &[
            "class",
            "type",
            "group",
            "size",
            "mass",
            "density",
            "shellinertia",
            "fromto",
            "pos",
            "quat",
            "axisangle",
            "xyaxes",
            "zaxis",
            "euler",
            "mesh",
        ],
    ),
    (
        "site",
        &[
            "name",
            "class",
            "type",
            "group",
            "pos",
            "quat",
            "material",
            "rgba",
            "size",
            "fromto",
            "axisangle",
            "xyaxes",
            "zaxis",
            "euler",
            "user",
        ],
        &["name", "class", "pos", "quat", "axisangle", "xyaxes", "zaxis", "euler"],
    ),
    (
        "inertial",
        &["pos", "quat", "mass", "diaginertia", "axisangle", "xyaxes", "zaxis", "euler", "fullinertia"],
        &["pos", "quat", "mass", "diaginertia", "axisangle", "xyaxes", "zaxis", "euler", "fullinertia"],
    ),
    (
        "frame",
        &["name", "childclass", "pos", "quat", "axisangle", "xyaxes", "zaxis", "euler"],
        &["childclass", "pos", "quat", "axisangle", "xyaxes", "zaxis", "euler"],
    ),
    (
        "compiler",
        &[
            "autolimits",
            "boundmass",
            "boundinertia",
            "settotalmass",
            "balanceinertia",
            "strippath",
            "coordinate",
            "angle",
            "fitaabb",
            "eulerseq",
            "meshdir",
            "texturedir",
            "discardvisual",
            "usethread",
            "fusestatic",
            "inertiafromgeom",
            "inertiagrouprange",
            "saveinertial",
            "assetdir",
            "alignfree",
        ],
        &[
            "boundmass",
            "boundinertia",
            "settotalmass",
            "balanceinertia",
            "coordinate",
            "angle",
            "eulerseq",
            "inertiafromgeom",
            "inertiagrouprange",
            "alignfree",
        ],
    ),
    (
        "option",
        &[
            "timestep",
            "apirate",
            "impratio",
            "tolerance",
            "ls_tolerance",
            "noslip_tolerance",
            "ccd_tolerance",
            "gravity",
            "wind",
            "magnetic",
            "density",
            "viscosity",
            "o_margin",
            "o_solref",
            "o_solimp",
            "o_friction",
            "integrator",
            "cone",
            "jacobian",
            "solver",
            "iterations",
            "ls_iterations",
            "noslip_iterations",
            "ccd_iterations",
            "sdf_iterations",
            "sdf_initpoints",
            "actuatorgroupdisable",
            "sleep_tolerance",
        ],
        &["gravity", "density", "viscosity"],
    ),
];

/// The read attribute that `name`, unknown to `element`'s schema, most likely misspells: `Some`
/// with the message's hint, `None` when it is known or near no read one.
pub(super) fn misspelt(element: &str, name: &str) -> Option<String> {
    let (_, known, read) = TABLE.iter().find(|(e, _, _)| *e == element)?;
    if known.contains(&name) || name.contains(':') {
        return None;
    }
    let hint = super::super::did_you_mean(name, read);
    (!hint.is_empty()).then_some(hint)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn typos_of_read_attributes_are_caught_and_known_ones_are_not() {
        assert_eq!(misspelt("joint", "dampnig").as_deref(), Some(", did you mean `damping`?"));
        assert_eq!(misspelt("geom", "desnity").as_deref(), Some(", did you mean `density`?"));
        assert_eq!(misspelt("joint", "solreflimit"), None);
        assert_eq!(misspelt("geom", "rgba"), None);
        // Far from every read attribute: an extension, not a typo of one.
        assert_eq!(misspelt("body", "xyzzy_extension"), None);
        assert_eq!(misspelt("actuator", "gainprm"), None);
    }
}
