//! Figures: the embedded band parses, every figure is written as SVG + PNG, the PNG decodes
//! and is not blank, the SVG carries the title and the axis labels, and bad input is an `Err`.

use std::fs;
use std::io::BufReader;
use std::path::PathBuf;

use pelvic_assist::report::plot::{
    plot_convergence, plot_ground_reaction, plot_histogram, plot_multipliers,
    plot_perturbed_starts, plot_tracking, Band, FigureError, Trace,
};

/// A fresh output folder under cargo's per-target temp dir.
fn out_dir(name: &str) -> PathBuf {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR"))
        .join("plot")
        .join(name);
    let _ = fs::remove_dir_all(&dir);
    fs::create_dir_all(&dir).unwrap();
    dir
}

/// Decode a PNG: (width, height, count of pixels that differ from the white background).
fn decode_png(path: &PathBuf) -> (u32, u32, usize) {
    let file = fs::File::open(path).unwrap();
    let mut reader = png::Decoder::new(BufReader::new(file)).read_info().unwrap();
    let mut buf = vec![0; reader.output_buffer_size().unwrap()];
    let info = reader.next_frame(&mut buf).unwrap();
    assert_eq!(info.color_type, png::ColorType::Rgb);
    let px = &buf[..info.buffer_size()];
    let non_white = px.chunks(3).filter(|p| p != &[255, 255, 255]).count();
    (info.width, info.height, non_white)
}

/// Count pixels of roughly the given colour (within `tol` per channel).
fn count_colour(path: &PathBuf, rgb: [u8; 3], tol: u8) -> usize {
    let file = fs::File::open(path).unwrap();
    let mut reader = png::Decoder::new(BufReader::new(file)).read_info().unwrap();
    let mut buf = vec![0; reader.output_buffer_size().unwrap()];
    let info = reader.next_frame(&mut buf).unwrap();
    buf[..info.buffer_size()]
        .chunks(3)
        .filter(|p| p.iter().zip(rgb).all(|(a, b)| a.abs_diff(b) <= tol))
        .count()
}

/// Band mean (desired) and a perturbed copy (actual) over `cycles` gait cycles.
fn traces(band: &Band, cycles: usize) -> (Vec<f64>, [Vec<f64>; 3], [Vec<f64>; 3]) {
    let n = band.pct.len();
    let mut pct = Vec::new();
    let mut desired: [Vec<f64>; 3] = Default::default();
    let mut actual: [Vec<f64>; 3] = Default::default();
    for c in 0..cycles {
        // Skip the duplicated 100 % / 0 % sample between cycles.
        let start = if c == 0 { 0 } else { 1 };
        for i in start..n {
            let p = band.pct[i] + 100.0 * c as f64;
            pct.push(p);
            for a in 0..3 {
                let m = band.mean_deg[a][i];
                desired[a].push(m);
                actual[a]
                    .push(0.8 * m + 0.6 * band.sd_deg[a][i] * (p * 0.09 + a as f64).sin() + 0.3);
            }
        }
    }
    (pct, desired, actual)
}

#[test]
fn embedded_band_parses() {
    let band = Band::embedded();
    assert_eq!(band.len(), 101);
    assert_eq!(band.pct.first(), Some(&0.0));
    assert_eq!(band.pct.last(), Some(&100.0));
    for a in 0..3 {
        assert_eq!(band.mean_deg[a].len(), 101);
        assert_eq!(band.sd_deg[a].len(), 101);
        assert!(band.sd_deg[a].iter().all(|&s| s > 0.0), "angle {a}");
        assert!(band.mean_deg[a].iter().all(|m| m.is_finite()));
    }
    // The committed file's first row (psi, theta, phi).
    assert_eq!(band.mean_deg[0][0], 0.64);
    assert_eq!(band.sd_deg[2][0], 4.567);
}

#[test]
fn band_parse_errors_and_skips() {
    assert!(matches!(Band::parse(""), Err(FigureError::Band(_))));
    assert!(Band::parse("").unwrap_err().to_string().contains("empty"));
    assert!(Band::parse("# only a comment\n").is_err());
    let header = "pct_gait_cycle,psi_mean_deg,psi_sd_deg,theta_mean_deg,theta_sd_deg,phi_mean_deg,phi_sd_deg";
    assert!(Band::parse(header)
        .unwrap_err()
        .to_string()
        .contains("no data row"));
    assert!(Band::parse("pct,psi\n0,1\n")
        .unwrap_err()
        .to_string()
        .contains("pct_gait_cycle"));
    let short = format!("{header}\n0,1,2\n");
    assert!(Band::parse(&short)
        .unwrap_err()
        .to_string()
        .contains("line 2"));
    let bad = format!("{header}\n0,1,x,1,1,1,1\n");
    assert!(Band::parse(&bad).unwrap_err().to_string().contains("'x'"));
    let neg = format!("{header}\n0,1,-1,1,1,1,1\n");
    assert!(Band::parse(&neg)
        .unwrap_err()
        .to_string()
        .contains("negative SD"));
    // A non-finite row is skipped, the others kept.
    let nan = format!("# c\n{header}\n0,1,1,1,1,1,1\n1,NaN,1,1,1,1,1\n2,1,1,1,1,1,1\n");
    let b = Band::parse(&nan).unwrap();
    assert_eq!(b.pct, vec![0.0, 2.0]);
}

#[test]
fn tracking_figure_is_written_and_readable() {
    let band = Band::embedded();
    let (pct, desired, actual) = traces(&band, 1);
    let dir = out_dir("tracking");
    let stem = dir.join("fig4.case-a");
    let title = "Tracking test: subject A, ability 0.5";
    plot_tracking(
        &stem,
        title,
        &Trace {
            pct: &pct,
            deg: [&actual[0], &actual[1], &actual[2]],
        },
        &Trace {
            pct: &pct,
            deg: [&desired[0], &desired[1], &desired[2]],
        },
        &band,
    )
    .unwrap();

    // The dot in the stem is kept: the files are fig4.case-a.{svg,png}.
    let png_path = dir.join("fig4.case-a.png");
    let svg_path = dir.join("fig4.case-a.svg");
    let (w, h, ink) = decode_png(&png_path);
    assert_eq!((w, h), (1000, 900));
    assert!(ink > 20_000, "PNG is nearly blank: {ink} non-white pixels");
    // Actual (blue), desired (vermilion) and the grey band are all visible.
    assert!(count_colour(&png_path, [0, 90, 181], 30) > 1000);
    assert!(count_colour(&png_path, [220, 50, 32], 30) > 500);
    assert!(count_colour(&png_path, [217, 217, 217], 3) > 10_000);

    let svg = fs::read_to_string(&svg_path).unwrap();
    assert!(svg.starts_with("<svg"));
    assert!(svg.contains(title));
    for label in [
        "Pelvic tilt φ (deg)",
        "Pelvic obliquity θ (deg)",
        "Pelvic rotation ψ (deg)",
        "Gait cycle (%)",
        "Actual",
        "Desired",
        "Healthy band (mean ± 1 SD)",
    ] {
        assert!(svg.contains(label), "SVG lacks '{label}'");
    }
    // Panels in the paper's order, top to bottom: tilt, obliquity, rotation.
    let at = |s: &str| svg.find(s).unwrap();
    assert!(at("Pelvic tilt") < at("Pelvic obliquity"));
    assert!(at("Pelvic obliquity") < at("Pelvic rotation"));
}

#[test]
fn multi_cycle_with_gaps_is_drawn() {
    let band = Band::embedded();
    let (pct, desired, mut actual) = traces(&band, 3);
    // A diverged tail and a hole: skipped, not a crash.
    for v in actual[2].iter_mut().skip(250) {
        *v = f64::NAN;
    }
    actual[0][40] = f64::INFINITY;
    let dir = out_dir("multi");
    let stem = dir.join("three_cycles");
    plot_tracking(
        &stem,
        "Three gait cycles",
        &Trace {
            pct: &pct,
            deg: [&actual[0], &actual[1], &actual[2]],
        },
        &Trace {
            pct: &pct,
            deg: [&desired[0], &desired[1], &desired[2]],
        },
        &band,
    )
    .unwrap();
    let (w, h, ink) = decode_png(&dir.join("three_cycles.png"));
    assert_eq!((w, h), (1000, 900));
    assert!(ink > 20_000);
    let svg = fs::read_to_string(dir.join("three_cycles.svg")).unwrap();
    assert!(svg.contains("\n300\n"), "x axis reaches 300 %");
}

#[test]
fn tracking_bad_input_is_err() {
    let band = Band::embedded();
    let dir = out_dir("bad");
    let stem = dir.join("bad");
    let x = [0.0, 50.0, 100.0];
    let y = [1.0, 2.0, 3.0];
    let ok = Trace {
        pct: &x,
        deg: [&y, &y, &y],
    };
    let empty = Trace {
        pct: &[],
        deg: [&[], &[], &[]],
    };
    let e = plot_tracking(&stem, "t", &empty, &ok, &band)
        .unwrap_err()
        .to_string();
    assert!(e.contains("actual") && e.contains("empty"), "{e}");
    let e = plot_tracking(&stem, "t", &ok, &empty, &band)
        .unwrap_err()
        .to_string();
    assert!(e.contains("desired"), "{e}");
    let short = [1.0, 2.0];
    let ragged = Trace {
        pct: &x,
        deg: [&y, &short, &y],
    };
    let e = plot_tracking(&stem, "t", &ragged, &ok, &band)
        .unwrap_err()
        .to_string();
    assert!(e.contains("theta has 2 samples but pct has 3"), "{e}");
    let nan = [f64::NAN; 3];
    let all_nan = Trace {
        pct: &x,
        deg: [&nan, &nan, &nan],
    };
    let e = plot_tracking(&stem, "t", &all_nan, &all_nan, &band)
        .unwrap_err()
        .to_string();
    assert!(e.contains("no finite"), "{e}");
    let far = [0.0, 1e300, 2.0];
    let huge = Trace {
        pct: &far,
        deg: [&y, &y, &y],
    };
    let e = plot_tracking(&stem, "t", &huge, &ok, &band)
        .unwrap_err()
        .to_string();
    assert!(e.contains("cycles"), "{e}");
    // Values near f64::MAX give an infinite axis width: an Err, not a hang in the tick code.
    let wide = [-1e308, 0.0, 1e308];
    let too_wide = Trace {
        pct: &x,
        deg: [&y, &wide, &y],
    };
    let e = plot_tracking(&stem, "t", &too_wide, &ok, &band)
        .unwrap_err()
        .to_string();
    assert!(e.contains("theta") && e.contains("too wide"), "{e}");
    let mut broken = band.clone();
    broken.sd_deg[1].pop();
    let e = plot_tracking(&stem, "t", &ok, &ok, &broken)
        .unwrap_err()
        .to_string();
    assert!(e.contains("band"), "{e}");
    // Nothing was written by the failures.
    assert!(!dir.join("bad.png").exists());
    // An empty band is allowed: the figure is drawn without one, and without its legend entry.
    let none = Band {
        pct: vec![],
        mean_deg: Default::default(),
        sd_deg: Default::default(),
        label: "Healthy band (mean ± 1 SD)".into(),
    };
    plot_tracking(&stem, "No band", &ok, &ok, &none).unwrap();
    let svg = fs::read_to_string(dir.join("bad.svg")).unwrap();
    assert!(!svg.contains("Healthy band"));
    // A path that cannot be written is an Err, not a panic.
    let blocker = dir.join("file");
    fs::write(&blocker, "x").unwrap();
    let e = plot_tracking(&blocker.join("sub").join("fig"), "t", &ok, &ok, &band).unwrap_err();
    assert!(
        matches!(&e, FigureError::Create { path, .. } if path.ends_with("sub")),
        "{e:?}"
    );
    assert!(e.to_string().contains("cannot"), "{e}");
    // Bad input is told apart from a failure to write.
    assert!(matches!(
        plot_tracking(&stem, "t", &empty, &ok, &band),
        Err(FigureError::Input(_))
    ));
}

#[test]
fn convergence_figure() {
    let dir = out_dir("convergence");
    let evals: Vec<f64> = (1..=60).map(|g| g as f64 * 12.0).collect();
    let mut best: Vec<f64> = evals
        .iter()
        .map(|e| 50.0 * (-e / 120.0).exp() + 1e-3)
        .collect();
    for i in 1..best.len() {
        if i % 7 == 0 {
            best[i] = best[i - 1]; // plateaus
        }
    }
    best[3] = f64::NAN;
    best[5] = 0.0; // no logarithm: skipped
    plot_convergence(&dir.join("conv"), "CMA-ES convergence", &evals, &best).unwrap();
    let (w, h, ink) = decode_png(&dir.join("conv.png"));
    assert_eq!((w, h), (800, 500));
    assert!(ink > 5_000);
    let svg = fs::read_to_string(dir.join("conv.svg")).unwrap();
    for s in [
        "CMA-ES convergence",
        "Objective evaluations",
        "log₁₀(best objective)",
        "2 non-finite",
    ] {
        assert!(svg.contains(s), "SVG lacks '{s}'");
    }

    let e = plot_convergence(&dir.join("x"), "t", &[], &[])
        .unwrap_err()
        .to_string();
    assert!(e.contains("empty"), "{e}");
    let e = plot_convergence(&dir.join("x"), "t", &[1.0, 2.0], &[1.0])
        .unwrap_err()
        .to_string();
    assert!(e.contains("2 evaluation counts but 1"), "{e}");
    let e = plot_convergence(&dir.join("x"), "t", &[1.0], &[-1.0])
        .unwrap_err()
        .to_string();
    assert!(e.contains("positive"), "{e}");
    let e = plot_convergence(&dir.join("x"), "t", &[-1e308, 1e308], &[1.0, 0.5])
        .unwrap_err()
        .to_string();
    assert!(e.contains("too wide"), "{e}");
    // A single point still plots.
    plot_convergence(&dir.join("one"), "t", &[10.0], &[0.5]).unwrap();
}

#[test]
fn histogram_figure() {
    let dir = out_dir("histogram");
    // A deterministic, roughly normal sample (sum of uniforms from an LCG).
    let mut s: u64 = 12345;
    let mut uni = || {
        s = s
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (s >> 11) as f64 / (1u64 << 53) as f64
    };
    let mut values: Vec<f64> = (0..2000)
        .map(|_| 2.0 + 1.5 * ((0..12).map(|_| uni()).sum::<f64>() - 6.0))
        .collect();
    values.push(f64::NAN);
    plot_histogram(
        &dir.join("mc"),
        "Monte-Carlo: peak tilt",
        "Peak tilt φ (deg)",
        &values,
        Some(2.5),
    )
    .unwrap();
    let (w, h, ink) = decode_png(&dir.join("mc.png"));
    assert_eq!((w, h), (800, 500));
    assert!(ink > 20_000);
    let svg = fs::read_to_string(dir.join("mc.svg")).unwrap();
    for s in [
        "Monte-Carlo: peak tilt",
        "Peak tilt φ (deg)",
        "Count",
        "Reference = 2.5",
        "n = 2000",
        "1 non-finite",
    ] {
        assert!(svg.contains(s), "SVG lacks '{s}'");
    }

    assert!(plot_histogram(&dir.join("x"), "t", "x", &[], None)
        .unwrap_err()
        .to_string()
        .contains("empty"));
    assert!(
        plot_histogram(&dir.join("x"), "t", "x", &[f64::NAN], Some(1.0))
            .unwrap_err()
            .to_string()
            .contains("finite")
    );
    let e = plot_histogram(&dir.join("x"), "t", "x", &[-1e308, 1e308], None)
        .unwrap_err()
        .to_string();
    assert!(e.contains("too wide"), "{e}");
    let e = plot_histogram(&dir.join("x"), "t", "x", &[0.0], Some(f64::MAX))
        .unwrap_err()
        .to_string();
    assert!(e.contains("too wide"), "{e}");
    // Degenerate samples and a far-away reference still plot.
    plot_histogram(&dir.join("same"), "t", "x", &[3.0; 10], Some(f64::NAN)).unwrap();
    plot_histogram(&dir.join("one"), "t", "x", &[0.0], Some(100.0)).unwrap();
}

#[test]
fn the_ground_reaction_figure_draws_both_curves_and_refuses_ragged_input() {
    let dir = out_dir("ground_reaction");
    let stem = dir.join("grf");
    let pct: Vec<f64> = (0..100).map(f64::from).collect();
    let model: Vec<f64> = pct.iter().map(|p| 700.0 + 50.0 * (p / 8.0).sin()).collect();
    let measured: Vec<f64> = pct.iter().map(|p| 680.0 + 90.0 * (p / 8.0).sin()).collect();
    let single: Vec<bool> = pct
        .iter()
        .map(|p| (15.0..48.0).contains(p) || *p > 65.0)
        .collect();
    plot_ground_reaction(&stem, "GRF test", &pct, &model, &measured, &single).unwrap();
    let svg = fs::read_to_string(dir.join("grf.svg")).unwrap();
    for want in [
        "GRF test",
        "Vertical ground reaction (N)",
        "Single support",
        "Measured",
    ] {
        assert!(svg.contains(want), "{want}");
    }
    let (w, h, ink) = decode_png(&dir.join("grf.png"));
    assert_eq!((w, h), (800, 500));
    assert!(ink > 5000, "{ink}");
    assert!(
        count_colour(&dir.join("grf.png"), [0, 90, 181], 30) > 200,
        "the model's line"
    );
    let e = plot_ground_reaction(&stem, "x", &pct, &model[..99], &measured, &single).unwrap_err();
    assert!(matches!(e, FigureError::Input(_)), "{e}");
    let nan = vec![f64::NAN; 100];
    assert!(plot_ground_reaction(&stem, "x", &pct, &nan, &nan, &single).is_err());
}

#[test]
fn floquet_figures_draw_their_points_and_refuse_bad_input() {
    let dir = out_dir("floquet");
    let stem = dir.join("multipliers");
    // Two sets; the blue one (ACTUAL, 0 90 181) appears only in the legend and its points.
    let sets = vec![
        (
            "a".to_string(),
            vec![[0.5, 0.5], [0.5, -0.5], [f64::NAN, 0.0]],
        ),
        ("b".to_string(), vec![[1.2, 0.0]]),
    ];
    plot_multipliers(&stem, "m", &sets).unwrap();
    let png = stem.with_extension("png");
    assert_eq!(decode_png(&png).0, 640);
    let three = vec![
        sets[0].clone(),
        sets[1].clone(),
        ("c".into(), vec![[0.0, 0.9]]),
    ];
    plot_multipliers(&stem, "m", &three).unwrap();
    assert!(
        count_colour(&png, [0, 90, 181], 8) > 100,
        "the third set is drawn"
    );
    // A huge multiplier does not shrink the unit circle: it sits hollow on the edge, and the
    // header names its modulus; an empty set keeps its place (and colour).
    let huge = vec![
        ("a".to_string(), vec![[0.5, 0.0]]),
        ("b: no periodic gait".to_string(), vec![]),
        ("c".to_string(), vec![[92.0, 0.0]]),
    ];
    plot_multipliers(&stem, "m", &huge).unwrap();
    let svg = std::fs::read_to_string(stem.with_extension("svg")).unwrap();
    assert!(svg.contains("largest |λ| = 92.000"), "{svg}");
    assert!(
        count_colour(&png, [0, 90, 181], 8) > 50,
        "the clipped point is drawn"
    );
    assert!(matches!(
        plot_multipliers(&stem, "m", &[]),
        Err(FigureError::Input(_))
    ));
    let starts_stem = dir.join("starts");
    let starts = vec![
        (
            true,
            vec![[1.0, 0.5, 0.2], [0.1, 0.05, 0.02], [0.01, 0.0, 0.0]],
        ),
        (false, vec![[1.0, 2.0, 0.2], [5.0, f64::INFINITY, 0.0]]),
    ];
    plot_perturbed_starts(&starts_stem, "s", &starts, 0.1).unwrap();
    assert!(decode_png(&starts_stem.with_extension("png")).2 > 1000);
    assert!(matches!(
        plot_perturbed_starts(&starts_stem, "s", &[], 0.1),
        Err(FigureError::Input(_))
    ));
}
