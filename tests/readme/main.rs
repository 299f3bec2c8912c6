//! The Rust quick start of README.md `## Embedding` is
//! examples/readme_quickstart.rs verbatim (checked by
//! capi/tests/ffi.rs::readme_snippets); this runs it.

mod quickstart {
    include!("../../examples/readme_quickstart.rs");
    pub fn run() -> respect::Result<()> {
        main()
    }
}

#[test]
fn readme_rust_quickstart_runs() {
    quickstart::run().expect("the README Rust quick start failed");
}
