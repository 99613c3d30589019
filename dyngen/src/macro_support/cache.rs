//! The macro's expansion cache: a crate that recompiles for an edit elsewhere gets the module
//! it had, without running the generator again.
//!
//! An entry is keyed by everything the expansion depends on: this build of dyngen (its
//! version and `DYNGEN_SOURCE_HASH`, the fingerprint of its source that `build.rs` takes), the
//! macro's arguments as written and the calling crate's folder; it holds the expansion's
//! text, its warnings, and every file the robot was read from with the length and hash of its
//! contents. A lookup serves the entry only when each of those files still has them, so an
//! edited robot file (or a file it includes) regenerates the module and replaces the entry.
//!
//! Entries live in `macro-cache/` under this crate's `OUT_DIR`, inside the target folder
//! (`target/<profile>/build/dyngen-<hash>/out/macro-cache/`). Each is written to a file of its
//! own and renamed into place, so that builds running side by side never read half an entry;
//! an entry of another build of dyngen is deleted when an entry is written. Deleting the folder
//! is always safe: the next build regenerates what it needs. `DYNGEN_NO_CACHE=1` turns the
//! cache off.

use std::hash::{Hash, Hasher};
use std::path::{Path, PathBuf};

/// The first line of every entry: its format.
const MAGIC: &str = "dyngen macro cache 1";

/// This build of dyngen: an entry of any other is never served.
pub const BUILD: &str = concat!(env!("CARGO_PKG_VERSION"), "-", env!("DYNGEN_SOURCE_HASH"));

/// A cached expansion: the module's tokens as text, the warnings about the robot, and the
/// files the robot was read from.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Entry {
    /// The module's tokens, as `TokenStream`'s text.
    pub tokens: String,
    /// The warnings about the robot file, each reported again at every expansion.
    pub warnings: Vec<String>,
    /// Every file the robot was read from.
    pub files: Vec<PathBuf>,
}

/// The cache folder of one expansion: its folder and its key.
pub struct Cache {
    dir: PathBuf,
    key: String,
}

/// An entry's text, read from the front.
struct Reader<'a>(&'a str);

impl<'a> Reader<'a> {
    /// The next line, without its newline.
    fn line(&mut self) -> Option<&'a str> {
        let (line, rest) = self.0.split_once('\n')?;
        self.0 = rest;
        Some(line)
    }

    /// The next n bytes, which a newline follows.
    fn take(&mut self, n: usize) -> Option<&'a str> {
        let (field, rest) = (self.0.get(..n)?, self.0.get(n..)?.strip_prefix('\n')?);
        self.0 = rest;
        Some(field)
    }
}

fn hash(bytes: &[u8]) -> u64 {
    let mut h = std::collections::hash_map::DefaultHasher::new();
    bytes.hash(&mut h);
    h.finish()
}

/// The length and hash of a file's contents, as an entry records them; `None` when it cannot
/// be read.
fn fingerprint(path: &Path) -> Option<(usize, u64)> {
    std::fs::read(path).ok().map(|b| (b.len(), hash(&b)))
}

impl Cache {
    /// The cache of the macro's default folder for the arguments `input` (as written) in the
    /// crate at `manifest_dir`, or `None` with `DYNGEN_NO_CACHE` set.
    pub fn for_macro(input: &str, manifest_dir: &Path) -> Option<Cache> {
        if std::env::var_os("DYNGEN_NO_CACHE").is_some_and(|v| !v.is_empty() && v != "0") {
            return None;
        }
        Some(Cache::new(&Path::new(env!("OUT_DIR")).join("macro-cache"), input, manifest_dir))
    }

    /// The cache in `dir` for the arguments `input` in the crate at `manifest_dir`.
    pub fn new(dir: &Path, input: &str, manifest_dir: &Path) -> Cache {
        let key = format!("{BUILD}\n{}\n{input}", manifest_dir.display());
        Cache { dir: dir.to_path_buf(), key }
    }

    /// The entry's file: this build's prefix, then the key's hash.
    fn path(&self) -> PathBuf {
        self.dir.join(format!("{BUILD}-{:016x}", hash(self.key.as_bytes())))
    }

    /// The entry for this key, if there is one whose files are all unchanged; anything
    /// unreadable or malformed is a miss.
    pub fn lookup(&self) -> Option<Entry> {
        let text = std::fs::read_to_string(self.path()).ok()?;
        let mut r = Reader(&text);
        if r.line()? != MAGIC {
            return None;
        }
        let counts: Vec<usize> = r.line()?.split(' ').map(|n| n.parse().ok()).collect::<Option<_>>()?;
        let &[key_len, files, warnings] = counts.as_slice() else { return None };
        if r.take(key_len)? != self.key {
            return None;
        }
        let mut entry = Entry { tokens: String::new(), warnings: Vec::new(), files: Vec::new() };
        for _ in 0..files {
            let numbers: Vec<u64> = r.line()?.split(' ').map(|n| n.parse().ok()).collect::<Option<_>>()?;
            let &[len, hash, path_len] = numbers.as_slice() else { return None };
            let path = PathBuf::from(r.take(usize::try_from(path_len).ok()?)?);
            if fingerprint(&path) != Some((usize::try_from(len).ok()?, hash)) {
                return None;
            }
            entry.files.push(path);
        }
        for _ in 0..warnings {
            let n = r.line()?.parse().ok()?;
            entry.warnings.push(r.take(n)?.to_string());
        }
        entry.tokens = r.0.to_string();
        Some(entry)
    }

    /// Writes the entry for this key (to a file of its own, renamed into place), and deletes
    /// the entries of other builds of dyngen. A file that cannot be read is not cached, and a
    /// cache that cannot be written is not an error: the next build generates again.
    pub fn store(&self, entry: &Entry) {
        let Some(prints) = entry.files.iter().map(|f| fingerprint(f)).collect::<Option<Vec<_>>>() else { return };
        let mut text =
            format!("{MAGIC}\n{} {} {}\n{}\n", self.key.len(), entry.files.len(), entry.warnings.len(), self.key);
        for (path, (len, hash)) in entry.files.iter().zip(prints) {
            let path = path.to_string_lossy();
            text.push_str(&format!("{len} {hash} {}\n{path}\n", path.len()));
        }
        for w in &entry.warnings {
            text.push_str(&format!("{}\n{w}\n", w.len()));
        }
        text.push_str(&entry.tokens);
        if std::fs::create_dir_all(&self.dir).is_err() {
            return;
        }
        let target = self.path();
        let unique = format!(
            ".{}.{}.{}",
            std::process::id(),
            std::time::SystemTime::now().duration_since(std::time::UNIX_EPOCH).map_or(0, |d| d.as_nanos()),
            hash(self.key.as_bytes())
        );
        let temporary = self.dir.join(unique);
        if std::fs::write(&temporary, text).is_err() || std::fs::rename(&temporary, &target).is_err() {
            let _ = std::fs::remove_file(&temporary);
            return;
        }
        // Entries of other builds of dyngen (and temporary files older than a minute, left by
        // a build that stopped) are never served again.
        let Ok(all) = std::fs::read_dir(&self.dir) else { return };
        for file in all.flatten() {
            let name = file.file_name().to_string_lossy().into_owned();
            let stale = if name.starts_with('.') {
                file.metadata()
                    .and_then(|m| m.modified())
                    .ok()
                    .and_then(|t| t.elapsed().ok())
                    .is_some_and(|age| age.as_secs() > 60)
            } else {
                !name.starts_with(&format!("{BUILD}-"))
            };
            if stale {
                let _ = std::fs::remove_file(file.path());
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A fresh folder under the system's temporary folder.
    fn folder(name: &str) -> PathBuf {
        let dir = std::env::temp_dir().join(format!("dyngen-cache-test-{name}-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).unwrap();
        dir
    }

    #[test]
    fn an_entry_is_served_until_a_file_it_was_read_from_changes() {
        let dir = folder("served");
        let robot = dir.join("arm.urdf");
        std::fs::write(&robot, "<robot name=\"arm\"/>").unwrap();
        let entry = Entry {
            tokens: "pub const DOF : usize = 1 ;\npub fn f () { }".into(),
            warnings: vec!["arm.urdf:1:2: a warning\nover two lines".into(), String::new()],
            files: vec![robot.clone()],
        };
        let cache = Cache::new(&dir.join("cache"), "\"arm.urdf\" , floating_base = true", &dir);
        assert_eq!(cache.lookup(), None, "an empty cache has nothing");
        cache.store(&entry);
        assert_eq!(cache.lookup(), Some(entry.clone()), "the entry as it was stored");
        // Other arguments or another crate are other keys.
        assert_eq!(Cache::new(&dir.join("cache"), "\"arm.urdf\"", &dir).lookup(), None);
        assert_eq!(Cache::new(&dir.join("cache"), "\"arm.urdf\" , floating_base = true", &robot).lookup(), None);
        // The same length, other contents: a miss.
        std::fs::write(&robot, "<robot name=\"ARM\"/>").unwrap();
        assert_eq!(cache.lookup(), None, "an edited robot file");
        std::fs::write(&robot, "<robot name=\"arm\"/>").unwrap();
        assert_eq!(cache.lookup(), Some(entry.clone()), "the file as it was");
        std::fs::remove_file(&robot).unwrap();
        assert_eq!(cache.lookup(), None, "a removed robot file");
        let _ = std::fs::remove_dir_all(&dir);
    }

    #[test]
    fn a_damaged_or_foreign_entry_is_a_miss_and_is_replaced() {
        let dir = folder("damaged");
        let robot = dir.join("arm.toml");
        std::fs::write(&robot, "name = \"arm\"").unwrap();
        let entry = Entry { tokens: "fn f () { }".into(), warnings: Vec::new(), files: vec![robot.clone()] };
        let cache = Cache::new(&dir.join("cache"), "\"arm.toml\"", &dir);
        cache.store(&entry);
        let path = cache.path();
        let whole = std::fs::read_to_string(&path).unwrap();
        // Cut anywhere in its header, the entry is a miss.
        let header = whole.len() - entry.tokens.len();
        for cut in 0..header {
            std::fs::write(&path, &whole[..cut]).unwrap();
            assert_eq!(cache.lookup(), None, "an entry cut at byte {cut}");
        }
        std::fs::write(&path, whole.replacen(MAGIC, "dyngen macro cache 0", 1)).unwrap();
        assert_eq!(cache.lookup(), None, "another format");
        // Another build's entry is deleted when this build writes one.
        let foreign = dir.join("cache").join("0.0.0-0000000000000000-0000000000000000");
        std::fs::write(&foreign, &whole).unwrap();
        cache.store(&entry);
        assert_eq!(cache.lookup(), Some(entry));
        assert!(!foreign.exists(), "another build's entry is gone");
        let _ = std::fs::remove_dir_all(&dir);
    }
}
