//! Unit tests of `tidy`.

use super::*;

/// The workspace root, or `TETHYS_TIDY_ROOT` (a copy of the tree, to see a check fail).
fn root() -> PathBuf {
    std::env::var_os("TETHYS_TIDY_ROOT").map_or_else(crate::workspace_root, PathBuf::from)
}

fn workspace_deps(root: &Path) -> Table {
    let ws = read_toml(&root.join("Cargo.toml"));
    ws.get("workspace")
        .and_then(|w| w.get("dependencies"))
        .and_then(Value::as_table)
        .cloned()
        .unwrap_or_default()
}

fn assert_none(violations: &[String]) {
    assert!(
        violations.is_empty(),
        "docs/ARCHITECTURE.md's rules are broken:\n  - {}",
        violations.join("\n  - ")
    );
}

/// Each crate depends only on the crates the map allows, and every crate is in the map.
#[test]
fn dependency_directions() {
    let root = root();
    let ws = workspace_deps(&root);
    let all = crates(&root);
    assert!(all.len() >= 14, "found only {} crates", all.len());
    let mut v = Vec::new();
    for c in &all {
        v.extend(direction_violations(
            &c.name,
            &dependencies(&c.manifest, &ws),
        ));
    }
    for (name, _, _) in ALLOWED {
        if !all.iter().any(|c| c.name == *name) {
            v.push(format!("ALLOWED lists {name}, which no longer exists"));
        }
    }
    assert_none(&v);
}

/// The component crates need no std-only dependency.
#[test]
fn no_std_crates_have_no_std_only_dependency() {
    let root = root();
    let ws = workspace_deps(&root);
    let all = crates(&root);
    let mut v = Vec::new();
    for name in NO_STD {
        let c = all
            .iter()
            .find(|c| c.name == *name)
            .unwrap_or_else(|| panic!("no crate {name}"));
        let lib = fs::read_to_string(c.dir.join("src/lib.rs")).expect("src/lib.rs");
        v.extend(no_std_violations(
            name,
            &c.manifest,
            &dependencies(&c.manifest, &ws),
            Some(&lib),
        ));
    }
    assert_none(&v);
}

/// Each crate has one integration binary, `tests/it/main.rs`.
#[test]
fn one_integration_binary_per_crate() {
    let mut v = Vec::new();
    let all = crates(&root());
    for c in &all {
        v.extend(test_layout_violations(c));
    }
    for (name, path, _) in OWN_BINARIES {
        if !all
            .iter()
            .any(|c| c.name == *name && c.dir.join(path).is_file())
        {
            v.push(format!(
                "OWN_BINARIES lists {name} {path}, which no longer exists"
            ));
        }
    }
    assert_none(&v);
}

/// Only the binaries' crates write files (A7).
#[test]
fn no_file_writes_below_the_binaries() {
    let mut v = Vec::new();
    for c in crates(&root())
        .iter()
        .filter(|c| !WRITERS.contains(&c.name.as_str()))
    {
        let mut files = Vec::new();
        rust_sources(&c.dir.join("src"), &mut files);
        files.sort();
        for file in files.iter().filter(|f| !f.ends_with("tests.rs")) {
            let text = fs::read_to_string(file).expect("source file");
            let rel = file
                .strip_prefix(&c.dir)
                .unwrap_or(file)
                .display()
                .to_string();
            v.extend(write_violations(&c.name, &rel, &text));
        }
    }
    assert_none(&v);
}

/// Unit tests sit in `src/<module>/tests.rs`, never inline in the module's file.
#[test]
fn unit_tests_sit_in_their_own_files() {
    let mut v = Vec::new();
    for c in crates(&root()) {
        let mut files = Vec::new();
        rust_sources(&c.dir.join("src"), &mut files);
        files.sort();
        for file in &files {
            let text = fs::read_to_string(file).expect("source file");
            let rel = file
                .strip_prefix(&c.dir)
                .unwrap_or(file)
                .display()
                .to_string();
            v.extend(inline_test_violations(&c.name, &rel, &text));
        }
    }
    assert_none(&v);
}

/// The inline-test check fails on an inline test module, and not on `mod tests;`.
#[test]
fn inline_test_check_can_fail() {
    let text =
        "fn f() {}\n#[cfg(test)]\nmod tests;\n#[cfg(test)]\nmod tests {\n    use super::*;\n}\n";
    let v = inline_test_violations("c", "src/lib.rs", text);
    assert!(
        v.len() == 1 && v[0].starts_with("c: src/lib.rs:5: an inline `mod tests {`"),
        "{v:?}"
    );
}

/// The write check fails on a write, and not on a comment about one.
#[test]
fn write_check_can_fail() {
    let text = "//! then `std::fs::write(path, svg)` in the binary\nfn f() {\n    std::fs::write(p, s)?;\n}\n";
    let v = write_violations("c", "src/lib.rs", text);
    assert!(
        v.len() == 1 && v[0].starts_with("c: src/lib.rs:3: `fs::write`"),
        "{v:?}"
    );
}

fn parse(text: &str) -> (Table, Vec<Dep>) {
    let ws: Table = toml::from_str(
        "nalgebra = { version = \"0.35\", default-features = false }\n\
         thiserror = \"2\"\n\
         tethys-core = { path = \"x\", default-features = false }\n",
    )
    .unwrap();
    let m: Table = toml::from_str(text).unwrap();
    let deps = dependencies(&m, &ws);
    (m, deps)
}

/// The direction check fails on an edge the map does not have (and on a crate it lacks).
#[test]
fn direction_check_can_fail() {
    let (_, deps) = parse("[dependencies]\ntethys-sim = { path = \"../tethys-sim\" }\n");
    let v = direction_violations("tethys-plant", &deps);
    assert!(
        v.len() == 1 && v[0].contains("tethys-plant depends on tethys-sim"),
        "{v:?}"
    );
    let (_, deps) = parse("[dev-dependencies]\ntethys-controllers = { path = \"x\" }\n");
    assert!(direction_violations("tethys-plot", &deps).is_empty());
    assert_eq!(direction_violations("tethys-surfaces", &deps).len(), 1);
    assert_eq!(direction_violations("tethys-new", &[]).len(), 1);
}

/// The no_std check fails on each way of pulling std in.
#[test]
fn no_std_check_can_fail() {
    let ok = "[features]\nstd = [\"nalgebra/std\"]\nurdf = [\"std\", \"dep:toml\"]\n\
              [dependencies]\nnalgebra.workspace = true\ntethys-core.workspace = true\n\
              libm = \"0.2\"\ntoml = { version = \"1\", optional = true }\n";
    let (m, deps) = parse(ok);
    assert_none(&no_std_violations("c", &m, &deps, None));
    for (bad, needle) in [
        (
            ok.replace(
                "toml = { version = \"1\", optional = true }",
                "toml = \"1\"",
            ),
            "needs std: make it",
        ),
        (
            ok.replace("\"std\", \"dep:toml\"", "\"dep:toml\""),
            "turns it on without `std`",
        ),
        (
            ok.replace("nalgebra.workspace = true", "nalgebra = \"0.35\""),
            "keeps its default features",
        ),
        (
            ok.replace("nalgebra.workspace = true", "thiserror.workspace = true"),
            "keeps its default features",
        ),
        (
            ok.replace(
                "nalgebra.workspace = true",
                "nalgebra = { workspace = true, features = [\"std\"] }",
            ),
            "turns on its `std` feature",
        ),
        (
            ok.replace("libm = \"0.2\"", "rand = \"0.9\""),
            "not classified",
        ),
        (
            ok.replace("std = [\"nalgebra/std\"]\n", ""),
            "no `std` feature",
        ),
    ] {
        let (m, deps) = parse(&bad);
        let v = no_std_violations("c", &m, &deps, None);
        assert!(v.iter().any(|x| x.contains(needle)), "{needle}: {v:?}");
    }
    let (m, deps) = parse(ok);
    let v = no_std_violations("c", &m, &deps, Some("#![deny(missing_docs)]"));
    assert!(v.iter().any(|x| x.contains("does not say")), "{v:?}");
}

/// The layout check fails on a second `[[test]]` and on a top-level test file.
#[test]
fn layout_check_can_fail() {
    let dir = std::env::temp_dir().join(format!("tethys-tidy-{}", std::process::id()));
    fs::create_dir_all(dir.join("tests/it")).unwrap();
    fs::write(dir.join("tests/it/main.rs"), "").unwrap();
    fs::create_dir_all(dir.join("tests/fixtures")).unwrap();
    let krate = |manifest: &str| Crate {
        name: "c".to_owned(),
        dir: dir.clone(),
        manifest: toml::from_str(manifest).unwrap(),
    };
    let one = "[[test]]\nname = \"it\"\npath = \"tests/it/main.rs\"\n";
    assert_none(&test_layout_violations(&krate(one)));
    let two = format!("{one}[[test]]\nname = \"b\"\npath = \"tests/b/main.rs\"\n");
    let v = test_layout_violations(&krate(&two));
    assert!(
        v.len() == 1 && v[0].contains("[[test]] tests/b/main.rs"),
        "{v:?}"
    );
    fs::write(dir.join("tests/extra.rs"), "").unwrap();
    let v = test_layout_violations(&krate(one));
    assert!(
        v.len() == 1 && v[0].contains("tests/extra.rs is a second"),
        "{v:?}"
    );
    fs::remove_file(dir.join("tests/extra.rs")).unwrap();
    fs::create_dir_all(dir.join("tests/other")).unwrap();
    fs::write(dir.join("tests/other/main.rs"), "").unwrap();
    let v = test_layout_violations(&krate(one));
    assert!(
        v.len() == 1 && v[0].contains("tests/other/ is a second"),
        "{v:?}"
    );
    fs::remove_dir_all(&dir).unwrap();
}
