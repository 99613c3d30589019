//! Fingerprints dyngen's own source for the macro's expansion cache
//! (`src/macro_support/cache.rs`): `DYNGEN_SOURCE_HASH` changes whenever a file under `src/`
//! or the manifest does, so that an expansion cached by one build of the generator is never
//! served by another (within a workspace the version alone does not change).

use std::hash::{Hash, Hasher};
use std::path::{Path, PathBuf};

fn files(dir: &Path, out: &mut Vec<PathBuf>) {
    let Ok(entries) = std::fs::read_dir(dir) else { return };
    for entry in entries.flatten() {
        let path = entry.path();
        if path.is_dir() {
            files(&path, out);
        } else {
            out.push(path);
        }
    }
}

fn main() {
    let root = PathBuf::from(std::env::var_os("CARGO_MANIFEST_DIR").expect("cargo sets CARGO_MANIFEST_DIR"));
    println!("cargo:rerun-if-changed=src");
    println!("cargo:rerun-if-changed=Cargo.toml");
    println!("cargo:rerun-if-changed=build.rs");
    let mut all = vec![root.join("Cargo.toml"), root.join("build.rs")];
    files(&root.join("src"), &mut all);
    all.sort();
    let mut hasher = std::collections::hash_map::DefaultHasher::new();
    for path in &all {
        path.strip_prefix(&root).unwrap_or(path).hash(&mut hasher);
        std::fs::read(path).unwrap_or_default().hash(&mut hasher);
    }
    println!("cargo:rustc-env=DYNGEN_SOURCE_HASH={:016x}", hasher.finish());
}
