//! Builds and runs the C and Python tests of `ffi-tests/` against the
//! librespect.a / librespect.so that cargo built for this test run, so that
//! `cargo test --workspace` runs the Rust, C and Python tests together.
//!
//! - every `ffi-tests/c/test_*.c` is compiled with
//!   `-std=c99 -Wall -Wextra -Wpedantic -Werror` against the static library,
//!   run, then compiled and run again under `-fsanitize=address,undefined`
//!   (the test checks that the sanitizer runtime really is linked);
//! - one C test is linked against the shared library;
//! - the header compiles and links as C++11;
//! - `python3 -m unittest` runs every `ffi-tests/python/test_*.py` with
//!   `RESPECT_LIB` pointing at the shared library.

use std::path::{Path, PathBuf};
use std::process::Command;

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .unwrap()
        .to_path_buf()
}

/// The directory that holds librespect.a and librespect.so, built for this
/// test run. `cargo test` does not build a package's staticlib/cdylib for its
/// integration tests, so the test builds them once (same profile, its own
/// target directory, so it never waits on the lock of the running cargo).
fn lib_dir() -> PathBuf {
    static DIR: std::sync::OnceLock<PathBuf> = std::sync::OnceLock::new();
    DIR.get_or_init(|| {
        let target = Path::new(env!("CARGO_TARGET_TMPDIR")).join("capi-build");
        let release = !cfg!(debug_assertions);
        let mut cmd = Command::new(env!("CARGO"));
        cmd.args(["build", "--quiet", "-p", "respect-capi", "--lib"])
            .arg("--manifest-path")
            .arg(root().join("Cargo.toml"))
            .env("CARGO_TARGET_DIR", &target);
        if release {
            cmd.arg("--release");
        }
        run(&mut cmd);
        let dir = target.join(if release { "release" } else { "debug" });
        assert!(
            dir.join("librespect.a").exists() && dir.join("librespect.so").exists(),
            "librespect.a/.so not found in {}",
            dir.display()
        );
        // The library's SONAME is librespect.so.<major>: programs linked
        // against it look for that name at run time.
        let soname = dir.join(concat!("librespect.so.", env!("CARGO_PKG_VERSION_MAJOR")));
        if !soname.exists() {
            std::os::unix::fs::symlink("librespect.so", &soname).unwrap();
        }
        dir
    })
    .clone()
}

fn out_dir() -> PathBuf {
    let d = Path::new(env!("CARGO_TARGET_TMPDIR")).join("ffi-tests");
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn c_tests() -> Vec<PathBuf> {
    let mut v: Vec<_> = std::fs::read_dir(root().join("ffi-tests/c"))
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| {
            let n = p.file_name().unwrap().to_string_lossy();
            n.starts_with("test_") && n.ends_with(".c")
        })
        .collect();
    v.sort();
    assert!(!v.is_empty(), "no C tests found");
    v
}

const CFLAGS: &[&str] = &[
    "-std=c99",
    "-Wall",
    "-Wextra",
    "-Wpedantic",
    "-Werror",
    "-O1",
    "-g",
];
const LIBS: &[&str] = &["-lm", "-lpthread", "-ldl"];

fn run(cmd: &mut Command) -> String {
    let out = cmd
        .output()
        .unwrap_or_else(|e| panic!("cannot run {cmd:?}: {e}"));
    let text = format!(
        "{}{}",
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(
        out.status.success(),
        "{cmd:?} failed ({}):\n{text}",
        out.status
    );
    text
}

fn compile(src: &Path, exe: &Path, extra: &[&str], link: &[String]) {
    let mut cmd = Command::new("gcc");
    cmd.args(CFLAGS)
        .args(extra)
        .arg("-I")
        .arg(root().join("include"))
        .arg("-I")
        .arg(root().join("ffi-tests/c"))
        .arg(src)
        .args(link)
        .args(LIBS)
        .arg("-o")
        .arg(exe);
    run(&mut cmd);
}

fn run_c(exe: &Path) {
    let text = run(Command::new(exe)
        .current_dir(root())
        .env("RESPECT_DATA", data_dir()));
    println!("{}: {}", exe.display(), text.lines().last().unwrap_or(""));
}

fn data_dir() -> PathBuf {
    root().join("../shared/data/wasp43b")
}

#[test]
fn c_tests_static() {
    let lib = lib_dir().join("librespect.a").display().to_string();
    for src in c_tests() {
        let exe = out_dir().join(src.file_stem().unwrap());
        compile(&src, &exe, &[], std::slice::from_ref(&lib));
        run_c(&exe);
    }
}

#[test]
fn c_tests_sanitized() {
    let lib = lib_dir().join("librespect.a").display().to_string();
    for src in c_tests() {
        let name = format!("{}-asan", src.file_stem().unwrap().to_string_lossy());
        let exe = out_dir().join(name);
        compile(
            &src,
            &exe,
            &[
                "-fsanitize=address,undefined",
                "-fno-sanitize-recover=all",
                "-fno-omit-frame-pointer",
            ],
            std::slice::from_ref(&lib),
        );
        let syms = run(Command::new("nm").arg(&exe));
        assert!(
            syms.contains("__asan_init"),
            "AddressSanitizer is not linked into {}",
            exe.display()
        );
        assert!(
            syms.contains("__ubsan_handle"),
            "UBSan is not linked into {}",
            exe.display()
        );
        run_c(&exe);
    }
}

#[test]
fn c_test_shared() {
    let dir = lib_dir();
    let src = root().join("ffi-tests/c/test_core.c");
    let exe = out_dir().join("test_core-shared");
    let link = vec![
        format!("-L{}", dir.display()),
        format!("-Wl,-rpath,{}", dir.display()),
        "-lrespect".to_string(),
    ];
    compile(&src, &exe, &[], &link);
    let ldd = run(Command::new("ldd").arg(&exe));
    assert!(
        ldd.contains("librespect.so"),
        "not linked against the shared library:\n{ldd}"
    );
    run_c(&exe);
}

#[test]
fn header_compiles_as_cpp() {
    let src = out_dir().join("header.cpp");
    std::fs::write(
        &src,
        "#include \"respect.h\"\n#include <cstdio>\nint main() { std::printf(\"%s\\n\", respect_version()); \
         return respect_status_message(RESPECT_OK) ? 0 : 1; }\n",
    )
    .unwrap();
    let exe = out_dir().join("header-cpp");
    let mut cmd = Command::new("g++");
    cmd.args([
        "-std=c++11",
        "-Wall",
        "-Wextra",
        "-Wpedantic",
        "-Werror",
        "-I",
    ])
    .arg(root().join("include"))
    .arg(&src)
    .arg(lib_dir().join("librespect.a"))
    .args(LIBS)
    .arg("-o")
    .arg(&exe);
    run(&mut cmd);
    run(&mut Command::new(&exe));
}

fn run_python_tests(python: &str, no_numpy: bool) {
    let out = Command::new(python)
        .args(["-m", "unittest", "discover", "-v", "-s"])
        .arg(root().join("ffi-tests/python"))
        .args(["-p", "test_*.py"])
        .env("RESPECT_LIB", lib_dir().join("librespect.so"))
        .env("RESPECT_DATA", data_dir())
        .env("RESPECT_NO_NUMPY", if no_numpy { "1" } else { "0" })
        .current_dir(root())
        .output()
        .unwrap_or_else(|e| panic!("cannot run {python}: {e}"));
    let text = String::from_utf8_lossy(&out.stderr).to_string();
    println!("{python} (no_numpy = {no_numpy}):\n{text}");
    assert!(
        out.status.success(),
        "Python tests failed under {python}:\n{text}"
    );
    let ran = text
        .lines()
        .find_map(|l| {
            l.strip_prefix("Ran ")
                .and_then(|r| r.split(' ').next()?.parse::<usize>().ok())
        })
        .unwrap_or(0);
    assert!(ran > 0, "no Python test ran:\n{text}");
}

/// The ctypes tests with the standard library only.
#[test]
fn python_ctypes_tests() {
    run_python_tests("python3", true);
}

/// The same tests under `$RESPECT_PYTHON` (a Python with numpy: the venv of
/// `.ci/run`), exercising the numpy paths of python/respect.py.
#[test]
fn python_ctypes_tests_numpy() {
    let Ok(py) = std::env::var("RESPECT_PYTHON") else {
        eprintln!("NOTICE: RESPECT_PYTHON unset; numpy paths of the Python module not run");
        return;
    };
    run_python_tests(&py, false);
}

/// `make install` into a temporary prefix (through DESTDIR too), then a C
/// program built with `pkg-config --cflags --libs respect` alone, and
/// `make uninstall` removing every installed file.
#[test]
fn install_and_pkg_config() {
    let tmp = out_dir().join("install");
    let _ = std::fs::remove_dir_all(&tmp);
    let prefix = tmp.join("prefix");
    let build = Path::new(env!("CARGO_TARGET_TMPDIR")).join("install-build");
    let make = |args: &[&str]| {
        run(Command::new("make")
            .arg("-s")
            .arg("-C")
            .arg(root())
            .args(args)
            .env("CARGO_TARGET_DIR", &build)
            .env("CARGO", env!("CARGO")))
    };
    make(&["install", &format!("PREFIX={}", prefix.display())]);
    let lib = prefix.join("lib");
    let so = lib.join(concat!("librespect.so.", env!("CARGO_PKG_VERSION")));
    assert!(so.exists() && lib.join("librespect.a").exists() && lib.join("librespect.so").exists());
    let soname = run(Command::new("readelf").arg("-d").arg(&so));
    assert!(
        soname.contains(concat!(
            "[librespect.so.",
            env!("CARGO_PKG_VERSION_MAJOR"),
            "]"
        )),
        "{soname}"
    );

    let pc = |args: &[&str]| {
        run(Command::new("pkg-config")
            .args(args)
            .arg("respect")
            .env("PKG_CONFIG_PATH", lib.join("pkgconfig")))
    };
    assert_eq!(pc(&["--modversion"]).trim(), env!("CARGO_PKG_VERSION"));
    let flags: Vec<String> = pc(&["--cflags", "--libs"])
        .split_whitespace()
        .map(String::from)
        .collect();
    let exe = tmp.join("test_core-installed");
    run(Command::new("gcc")
        .args(CFLAGS)
        .arg("-I")
        .arg(root().join("ffi-tests/c"))
        .arg(root().join("ffi-tests/c/test_core.c"))
        .args(&flags)
        .arg("-lm")
        .arg("-o")
        .arg(&exe));
    let ldd = run(Command::new("ldd").arg(&exe).env("LD_LIBRARY_PATH", &lib));
    assert!(
        ldd.contains(&lib.join("librespect.so.0").display().to_string()),
        "{ldd}"
    );
    run(Command::new(&exe).env("LD_LIBRARY_PATH", &lib));

    let stage = tmp.join("stage");
    make(&[
        "install",
        "PREFIX=/opt/respect",
        &format!("DESTDIR={}", stage.display()),
    ]);
    let staged_pc =
        std::fs::read_to_string(stage.join("opt/respect/lib/pkgconfig/respect.pc")).unwrap();
    assert!(staged_pc.contains("prefix=/opt/respect"), "{staged_pc}");
    make(&[
        "uninstall",
        "PREFIX=/opt/respect",
        &format!("DESTDIR={}", stage.display()),
    ]);
    make(&["uninstall", &format!("PREFIX={}", prefix.display())]);
    for dir in [
        lib.clone(),
        prefix.join("include"),
        stage.join("opt/respect/lib"),
    ] {
        let left: Vec<_> = std::fs::read_dir(&dir)
            .unwrap()
            .filter_map(|e| {
                let e = e.unwrap();
                e.file_type().unwrap().is_file().then(|| e.path())
            })
            .collect();
        assert!(left.is_empty(), "uninstall left {left:?}");
    }
}

/// python/respect/_api.py and fortran/respect.f90 are generated from the
/// header by scripts/gen_bindings.py; they must be up to date.
#[test]
fn bindings_are_generated_from_header() {
    run(Command::new("python3")
        .arg(root().join("scripts/gen_bindings.py"))
        .arg("--check"));
}

/// The Fortran example (which checks its own results) built with
/// `gfortran -std=f2008 -Wall -Werror` against the static and the shared library.
#[test]
fn fortran_example() {
    if Command::new("gfortran").arg("--version").output().is_err() {
        assert!(
            std::env::var_os("CI").is_none(),
            "gfortran is missing in CI (.ci/run installs it)"
        );
        eprintln!("NOTICE: gfortran not found; Fortran example not built");
        return;
    }
    let dir = lib_dir();
    let out = out_dir().join("fortran");
    std::fs::create_dir_all(&out).unwrap();
    let srcs = [
        root().join("fortran/respect.f90"),
        root().join("fortran/example.f90"),
    ];
    for (name, link) in [
        (
            "example-static",
            vec![dir.join("librespect.a").display().to_string()],
        ),
        (
            "example-shared",
            vec![
                format!("-L{}", dir.display()),
                format!("-Wl,-rpath,{}", dir.display()),
                "-lrespect".into(),
            ],
        ),
    ] {
        let exe = out.join(name);
        run(Command::new("gfortran")
            .args(["-std=f2008", "-Wall", "-Werror", "-J"])
            .arg(&out)
            .args(&srcs)
            .args(&link)
            .args(LIBS)
            .arg("-o")
            .arg(&exe));
        let text = run(Command::new(&exe).env_remove("LD_LIBRARY_PATH"));
        assert!(text.contains("all checks passed"), "{text}");
    }
}

/// Every `c-examples/*.c` compiled with `-std=c99 -Wall -Wextra -Werror`
/// (OpenMP for the parallel one) against the static library, and run;
/// `resolve_wasp43b` reads the published WASP-43b disk spectra. Each example
/// checks its own results and exits non-zero on failure.
#[test]
fn c_examples_build_and_run() {
    let mut srcs: Vec<PathBuf> = std::fs::read_dir(root().join("c-examples"))
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "c"))
        .collect();
    srcs.sort();
    let lib = lib_dir().join("librespect.a").display().to_string();
    for src in srcs {
        let stem = src.file_stem().unwrap().to_string_lossy().to_string();
        for (suffix, extra) in [
            ("", vec![]),
            (
                "-asan",
                vec!["-fsanitize=address,undefined", "-fno-sanitize-recover=all"],
            ),
        ] {
            let exe = out_dir().join(format!("example-{stem}{suffix}"));
            let mut flags = vec!["-std=c99", "-O1", "-g", "-Wall", "-Wextra", "-Werror"];
            flags.extend(extra);
            if stem.contains("parallel") {
                flags.push("-fopenmp");
            }
            let mut cmd = Command::new("gcc");
            cmd.args(&flags)
                .arg("-I")
                .arg(root().join("include"))
                .arg(&src)
                .arg(&lib)
                .args(LIBS)
                .arg("-o")
                .arg(&exe);
            run(&mut cmd);
            let mut cmd = Command::new(&exe);
            if stem == "resolve_wasp43b" {
                let csv = data_dir().join("stevenson2017_disk_spectra.csv");
                if !csv.exists() {
                    eprintln!("NOTICE: {} absent; resolve_wasp43b not run", csv.display());
                    continue;
                }
                cmd.arg(csv);
            }
            let text = run(&mut cmd);
            println!("{stem}{suffix}: {} lines of output", text.lines().count());
        }
    }
}
