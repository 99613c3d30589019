//! The synthetic chains and tree in `tests/robots/` are what `chain_urdf` and `tree_urdf` make (set DYNGEN_BLESS=1 to
//! rewrite them).

use dyngen_tests::synthetic::{chain_urdf, tree_urdf};

#[test]
fn committed_chains_are_up_to_date() {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("robots");
    let files = [12, 24, 36].map(|n| (format!("chain{n}.urdf"), chain_urdf(n)));
    for (name, text) in files.into_iter().chain([("tree14.urdf".to_string(), tree_urdf())]) {
        let path = dir.join(name);
        if std::env::var_os("DYNGEN_BLESS").is_some() {
            std::fs::write(&path, &text).unwrap();
        }
        let committed = std::fs::read_to_string(&path).unwrap_or_default();
        assert!(committed == text, "{} is stale: rerun with DYNGEN_BLESS=1", path.display());
    }
}
