//! `include/respect.h` must equal what cbindgen (pinned in Cargo.toml)
//! generates from `src/ffi/`. Regenerate with
//! `RESPECT_BLESS=1 cargo test --features ffi --test header`.

use std::path::Path;

#[test]
fn header_matches_source() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let config = cbindgen::Config::from_file(root.join("cbindgen.toml")).expect("cbindgen.toml");
    let mut generated = Vec::new();
    cbindgen::Builder::new()
        .with_config(config)
        .with_src(root.join("src/ffi/mod.rs"))
        .generate()
        .expect("cbindgen generates the header")
        .write(&mut generated);
    let generated = String::from_utf8(generated).unwrap();
    let path = root.join("include/respect.h");
    if std::env::var_os("RESPECT_BLESS").is_some() {
        std::fs::write(&path, &generated).unwrap();
        return;
    }
    let checked_in = std::fs::read_to_string(&path).unwrap_or_default();
    assert!(
        checked_in == generated,
        "include/respect.h drifted from src/ffi/: regenerate with \
         RESPECT_BLESS=1 cargo test --features ffi --test header"
    );
}

#[test]
fn version_macros_match_cargo_toml() {
    let h =
        std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("include/respect.h"))
            .unwrap();
    for (name, want) in [
        ("RESPECT_VERSION_MAJOR", env!("CARGO_PKG_VERSION_MAJOR")),
        ("RESPECT_VERSION_MINOR", env!("CARGO_PKG_VERSION_MINOR")),
        ("RESPECT_VERSION_PATCH", env!("CARGO_PKG_VERSION_PATCH")),
    ] {
        let line = format!("#define {name} {want}");
        assert!(h.contains(&line), "header lacks `{line}`");
    }
    let v = unsafe { std::ffi::CStr::from_ptr(respect::ffi::respect_version()) };
    assert_eq!(v.to_str().unwrap(), env!("CARGO_PKG_VERSION"));
}
