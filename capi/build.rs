//! Gives librespect.so the SONAME librespect.so.<major>, so that programs
//! linked against an installed copy keep working across compatible updates.
fn main() {
    let major = std::env::var("CARGO_PKG_VERSION_MAJOR").unwrap();
    if std::env::var("CARGO_CFG_TARGET_OS").as_deref() == Ok("linux") {
        println!("cargo:rustc-cdylib-link-arg=-Wl,-soname,librespect.so.{major}");
    }
}
