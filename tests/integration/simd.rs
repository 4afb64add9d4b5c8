//! The SIMD per-pixel passes (several pixels at once, `src/shading/lanes.rs`) on every
//! instruction set against the plain per-pixel path (`PHONG_FIGURES_SIMD=off`): the same bytes
//! for every mode, on the extremes of docs/stability.md.

use super::support::phong_figures;

/// The PNG `render ARGS` writes on the instruction set `simd` asks for (`PHONG_FIGURES_SIMD`:
/// `auto`, the CPU's widest; `avx512`; `avx2`; `scalar`, the one-lane backend of a CPU without AVX2;
/// `off`, the plain per-pixel path).
fn render(args: &[&str], simd: &str) -> Vec<u8> {
    let mut command = phong_figures();
    command.env("PHONG_FIGURES_SIMD", simd);
    let assert = command
        .arg("render")
        .args(args)
        .args(["-o", "-"])
        .assert()
        .success();
    assert.get_output().stdout.clone()
}

#[test]
fn every_instruction_set_and_the_scalar_pass_give_the_same_bytes_in_every_mode_at_the_extremes() {
    // Odd sizes, so spans end inside a group of lanes (the last group overlapping the one
    // before it); the stability table's extremes.
    let scenes: &[&[&str]] = &[
        &["--size", "97"],
        &[
            "--size",
            "131",
            "--shininess",
            "1e6",
            "--light-dir",
            "0,0,-1",
        ],
        &[
            "--size",
            "131",
            "--shininess",
            "1e7",
            "--light-dir",
            "0,0,-1",
        ],
        &["--size", "101", "--shininess", "0"],
        &["--size", "101", "--shininess", "0.5"],
        &["--size", "89", "--light-dir", "-1,0,0"],
        &["--size", "89", "--light-dir", "0.3,0.1,0.999"],
        &["--size", "89", "--light-dir", "0,0,1"],
        &[
            "--size",
            "83",
            "--ambient",
            "0",
            "--diffuse",
            "0",
            "--specular",
            "0",
        ],
        &["--size", "83", "--light-colour", "0,0,0"],
        &["--size", "95", "--tone", "reinhard", "--specular", "2"],
        &["--size", "95", "--linear", "--colour", "1,0,0.5"],
        &["--size", "77", "--vertices", "5"],
        &["--size", "160", "--vertices", "20000"],
        &["--size", "99", "--object", "terrain"],
        &["--size", "99", "--object", "terrain", "--elevation", "40"],
        &["--size", "99", "--object", "cube"],
    ];
    for scene in scenes {
        for mode in ["flat", "gouraud", "phong", "analytic"] {
            let mut args = scene.to_vec();
            args.extend(["--shading", mode]);
            let one = render(&args, "off");
            assert!(!one.is_empty());
            // `auto` is what this CPU gets by default (its widest), `avx512` and `avx2` each
            // where the CPU has it (else the one-lane backend), `scalar` what a CPU without AVX2
            // runs.
            for simd in ["auto", "avx512", "avx2", "scalar"] {
                let wide = render(&args, simd);
                assert!(wide == one, "{args:?}: {simd} and the scalar pass differ");
            }
        }
    }
}

/// The PNG `render ARGS` writes with glibc told not to use its FMA and AVX2 variants of the
/// maths functions (`GLIBC_TUNABLES`; glibc picks `__expf_fma` on this machine type and
/// `__expf_sse2` on a CPU without FMA). A C library that is not glibc ignores the variable.
fn render_without_fma_libm(args: &[&str]) -> Vec<u8> {
    let assert = phong_figures()
        .env(
            "GLIBC_TUNABLES",
            "glibc.cpu.hwcaps=-AVX2_Usable,-FMA_Usable,-AVX2,-FMA,-FMA4",
        )
        .arg("render")
        .args(args)
        .args(["-o", "-"])
        .assert()
        .success();
    assert.get_output().stdout.clone()
}

#[test]
fn the_maths_librarys_cpu_variants_give_the_same_bytes() {
    // The scenes that called the C library's expf, log1pf and powf, whose code glibc picks by
    // CPU, before the lobe and the sRGB curve had their own (`shading::exp_ln`): every shininess
    // regime of docs/stability.md, linear mode, Blinn-Phong's lobe, a point light.
    let scenes: &[&[&str]] = &[
        &["--size", "257", "--shading", "phong"],
        &[
            "--size",
            "257",
            "--shading",
            "analytic",
            "--shininess",
            "0.5",
        ],
        &["--size", "131", "--shading", "phong", "--shininess", "1e6"],
        &[
            "--size",
            "131",
            "--shading",
            "analytic",
            "--shininess",
            "1e7",
        ],
        &[
            "--size",
            "131",
            "--shading",
            "gouraud",
            "--shininess",
            "256",
        ],
        &["--size", "131", "--shading", "phong", "--linear"],
        &[
            "--size",
            "131",
            "--shading",
            "phong",
            "--specular-model",
            "blinn",
        ],
        &[
            "--size",
            "131",
            "--shading",
            "phong",
            "--light",
            "point:pos=1,1,2",
        ],
    ];
    for args in scenes {
        let (here, other) = (render(args, "auto"), render_without_fma_libm(args));
        assert!(!here.is_empty());
        assert!(
            here == other,
            "{args:?}: the C library's FMA and plain variants give different bytes"
        );
    }
}
