//! The synthetic chains in `tests/robots/` are what `chain_urdf` makes (set DYNGEN_BLESS=1 to
//! rewrite them).

use dyngen_tests::synthetic::chain_urdf;

#[test]
fn committed_chains_are_up_to_date() {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("robots");
    for n in [12, 24, 36] {
        let path = dir.join(format!("chain{n}.urdf"));
        let text = chain_urdf(n);
        if std::env::var_os("DYNGEN_BLESS").is_some() {
            std::fs::write(&path, &text).unwrap();
        }
        let committed = std::fs::read_to_string(&path).unwrap_or_default();
        assert!(committed == text, "{} is stale: rerun with DYNGEN_BLESS=1", path.display());
    }
}
