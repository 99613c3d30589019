//! The emitted contact functions on the Talos humanoid (talos_reduced, a free flyer, 38
//! coordinates) standing on both soles as surfaces (CONTACT_6D): the module a user of the
//! `surface_contacts` option builds, against Pinocchio 4.1's `constraintDynamics` and
//! `impulseDynamics` (the fixture `pinocchio_talos_floating.json`), and its derivatives against
//! central differences of its own functions. `floating.rs` checks the same solutions at graph
//! level (our M, h, Jacobians and drifts in a KKT system); this checks the Rust that is emitted
//! from them.
//!
//! The project does not ship the URDF (CC BY-NC-ND): `.ci/fetch-talos` takes it from
//! example-robot-data on PyPI into `target/erd/`, and `.ci/run` runs this test with the test
//! crate's `talos` feature (its module takes a minute or two to build).

#[allow(deprecated)]
mod talos {
    dyngen_macros::dynamics!(
        "../target/erd/talos_reduced.urdf",
        floating_base = true,
        snap_tolerance = 1e-9,
        friction = false,
        derivatives = false,
        identification = false,
        contact_derivatives = true,
        frames = ["left_sole_link", "right_sole_link"],
        surface_contacts = ["left_sole_link", "right_sole_link"]
    );
}

use dyngen_tests::{array, assert_close, numbers};

type Q = [f64; talos::NQ];
type V = [f64; talos::NV];

/// The fixture's states: q, v and the torques of its contact cases.
fn states() -> Vec<serde_json::Value> {
    let fixture = dyngen_tests::fixture("pinocchio_talos_floating.json");
    fixture["robots"]["talos_reduced.urdf"]["states"].as_array().unwrap().clone()
}

/// `contact_dynamics` and `impulse_dynamics` against Pinocchio's, to 1e-8 relative, on both
/// soles and on one, at every state of the fixture.
#[test]
fn talos_surface_contacts_match_pinocchio() {
    assert_eq!((talos::NQ, talos::NV, talos::CONTACT_ROWS), (39, 38, 6));
    assert_eq!(talos::SURFACE_CONTACTS, [true, true]);
    let mut cases = 0;
    for s in states() {
        let (q, v, tau): (Q, V, V) = (array(&s["q"]), array(&s["v"]), array(&s["tau_in"]));
        for case in s["surface_contacts"].as_array().unwrap() {
            let flags: Vec<bool> = case["contacts"].as_array().unwrap().iter().map(|b| b.as_bool().unwrap()).collect();
            let flags: [bool; 2] = flags.try_into().unwrap();
            let (a, f) = talos::contact_dynamics(&q, &v, &tau, &flags);
            assert_close(&format!("qdd {flags:?}"), &a, &numbers(&case["a"]), 1e-8);
            assert_close(&format!("forces {flags:?}"), f.as_flattened(), &numbers(&case["forces"]), 1e-8);
            let e = case["restitution"].as_f64().unwrap();
            let (after, l) = talos::impulse_dynamics(&q, &v, &flags, e);
            assert_close(&format!("qd after {flags:?}"), &after, &numbers(&case["v_after"]), 1e-8);
            assert_close(&format!("impulses {flags:?}"), l.as_flattened(), &numbers(&case["impulses"]), 1e-8);
            cases += 1;
        }
    }
    assert_eq!(cases, 4, "2 states, 2 contact sets");
}

/// Every contact derivative of the module against central differences of its functions
/// ([`dyngen_tests::contact_derivatives_against_differences`]) on both soles at the fixture's
/// first state.
#[test]
fn talos_contact_derivatives_are_those_of_the_functions() {
    let s = &states()[0];
    let (q, v, tau): (Q, V, V) = (array(&s["q"]), array(&s["v"]), array(&s["tau_in"]));
    dyngen_tests::contact_derivatives_against_differences!(talos, q, v, tau, [true, true]);
}
