//! Each lobe's `sample` against its `eval` and `pdf`, as Mitsuba's
//! `src/bsdfs/tests` do: a chi-square test of the sampled directions'
//! histogram against the density integrated over each bin, and the
//! sampled weight against eval / pdf. Blends and white furnaces too.

use super::*;
use crate::geometry::warp;
use crate::maths;
use std::f32::consts::TAU;

/// A small seeded generator (SplitMix64).
struct Numbers(u64);

impl Numbers {
    fn next(&mut self) -> f32 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        ((z ^ (z >> 31)) >> 40) as f32 / (1u64 << 24) as f32
    }
}

const THETA_BINS: usize = 16;
const PHI_BINS: usize = 32;
const SAMPLES: usize = 400_000;

/// The bin of a unit direction: cos θ in [−1, 1] in equal steps, φ in equal steps.
fn bin_of(direction: Vec3) -> usize {
    let cos = direction.z.clamp(-1.0, 1.0);
    let theta_bin = (((cos + 1.0) * 0.5 * THETA_BINS as f32) as usize).min(THETA_BINS - 1);
    let mut phi = maths::atan2(direction.y, direction.x);
    if phi < 0.0 {
        phi += TAU;
    }
    let phi_bin = ((phi / TAU * PHI_BINS as f32) as usize).min(PHI_BINS - 1);
    theta_bin * PHI_BINS + phi_bin
}

/// The expected fraction of samples per bin: the density integrated over
/// each bin of (cos θ, φ) space (dω = d cos θ dφ), adaptively: a cell is
/// split in four until its four children agree with it.
fn expected_fractions(pdf: &dyn Fn(Vec3) -> f32) -> Vec<f64> {
    let mut fractions = vec![0.0f64; THETA_BINS * PHI_BINS];
    for i in 0..THETA_BINS {
        let cos = (
            -1.0 + 2.0 * i as f64 / THETA_BINS as f64,
            -1.0 + 2.0 * (i + 1) as f64 / THETA_BINS as f64,
        );
        for j in 0..PHI_BINS {
            let phi = (
                f64::from(TAU) * j as f64 / PHI_BINS as f64,
                f64::from(TAU) * (j + 1) as f64 / PHI_BINS as f64,
            );
            fractions[i * PHI_BINS + j] = integrate(pdf, cos, phi, 0);
        }
    }
    fractions
}

/// ∫ pdf over the cell `cos` × `phi`.
fn integrate(pdf: &dyn Fn(Vec3) -> f32, cos: (f64, f64), phi: (f64, f64), depth: u32) -> f64 {
    let at = |c: f64, p: f64| {
        let sin = (1.0 - c * c).max(0.0).sqrt();
        let (phi_sin, phi_cos) = maths::sin_cos(p as f32);
        f64::from(pdf(Vec3::new(sin as f32 * phi_cos, sin as f32 * phi_sin, c as f32)))
    };
    let area = (cos.1 - cos.0) * (phi.1 - phi.0);
    let (cm, pm) = ((cos.0 + cos.1) * 0.5, (phi.0 + phi.1) * 0.5);
    let coarse = at(cm, pm) * area;
    let quarter = |c0: f64, c1: f64, p0: f64, p1: f64| at((c0 + c1) * 0.5, (p0 + p1) * 0.5) * area * 0.25;
    let children = [
        (cos.0, cm, phi.0, pm),
        (cm, cos.1, phi.0, pm),
        (cos.0, cm, pm, phi.1),
        (cm, cos.1, pm, phi.1),
    ];
    let fine: f64 = children.iter().map(|&(c0, c1, p0, p1)| quarter(c0, c1, p0, p1)).sum();
    if depth >= 7 || ((fine - coarse).abs() < 1e-6 && depth >= 2) {
        return fine;
    }
    children
        .iter()
        .map(|&(c0, c1, p0, p1)| integrate(pdf, (c0, c1), (p0, p1), depth + 1))
        .sum()
}

/// Pearson's chi-square of `observed` counts of `total` samples against
/// `expected` fractions, pooling bins expecting fewer than 5 samples;
/// returns (statistic, degrees of freedom).
fn chi_square(observed: &[u64], expected: &[f64], total: usize) -> (f64, usize) {
    let mut statistic = 0.0;
    let mut bins = 0usize;
    let (mut pooled_observed, mut pooled_expected) = (0.0, 0.0);
    for (&seen, &fraction) in observed.iter().zip(expected) {
        let wanted = fraction * total as f64;
        if wanted < 5.0 {
            pooled_observed += seen as f64;
            pooled_expected += wanted;
            continue;
        }
        statistic += (seen as f64 - wanted).powi(2) / wanted;
        bins += 1;
    }
    if pooled_expected >= 5.0 {
        statistic += (pooled_observed - pooled_expected).powi(2) / pooled_expected;
        bins += 1;
    }
    (statistic, bins.saturating_sub(1))
}

/// The chi-square value a statistic with `freedom` degrees exceeds with
/// probability 10⁻⁴ (Wilson–Hilferty), so a correct sampler fails one run in 10⁴.
fn critical_value(freedom: usize) -> f64 {
    let k = freedom as f64;
    let z = 3.719; // the standard normal's 1 − 10⁻⁴ quantile
    k * (1.0 - 2.0 / (9.0 * k) + z * (2.0 / (9.0 * k)).sqrt()).powi(3)
}

/// Samples `bsdf` from `wo` and checks the histogram of its non-delta
/// directions against its pdf, each weight against eval / pdf, and that
/// the mean weight is the albedo ∫ eval dω. Narrow lobes (α below 0.2)
/// skip the histogram and the albedo: their integrals need a finer
/// quadrature than a test can afford; each sample's weight and density
/// are checked all the same (the broad lobes share their code).
fn check(name: &str, bsdf: &Bsdf, wo: Vec3) {
    check_with(name, bsdf, wo, true);
}

fn check_with(name: &str, bsdf: &Bsdf, wo: Vec3, histogram: bool) {
    let mut numbers = Numbers(0x5EED ^ name.len() as u64);
    let mut observed = vec![0u64; THETA_BINS * PHI_BINS];
    let mut non_delta = 0usize;
    let mut mean_weight = Vec3::ZERO;
    let mut delta_weight = Vec3::ZERO;
    for _ in 0..SAMPLES {
        let (pick, u, u2) = (numbers.next(), numbers.next(), (numbers.next(), numbers.next()));
        let Some(sample) = bsdf.sample(wo, pick, u, u2) else {
            continue;
        };
        assert!((sample.wi.length() - 1.0).abs() < 1e-3, "{name}: {:?}", sample.wi);
        assert!(
            sample.weight.is_finite() && sample.weight.min_element() >= 0.0,
            "{name}: {sample:?}"
        );
        if sample.delta {
            delta_weight += sample.weight;
            continue;
        }
        non_delta += 1;
        observed[bin_of(sample.wi)] += 1;
        mean_weight += sample.weight;
        let pdf = bsdf.pdf(wo, sample.wi);
        assert!(
            (pdf - sample.pdf).abs() <= 1e-3 * pdf.max(1.0),
            "{name}: pdf {pdf} vs {}",
            sample.pdf
        );
        let expected = bsdf.eval(wo, sample.wi) / pdf;
        assert!(
            (expected - sample.weight).abs().max_element() <= 1e-3 * expected.max_element().max(1.0),
            "{name}: weight {} vs eval/pdf {expected}",
            sample.weight
        );
    }
    let fractions = expected_fractions(&|wi| bsdf.pdf(wo, wi));
    let expected_total: f64 = fractions.iter().sum();
    if non_delta > 0 && histogram {
        // The histogram of the non-delta directions follows pdf / (its integral).
        let normalised: Vec<f64> = fractions.iter().map(|f| f / expected_total).collect();
        let (statistic, freedom) = chi_square(&observed, &normalised, non_delta);
        assert!(
            statistic < critical_value(freedom),
            "{name}: chi-square {statistic:.1} with {freedom} degrees of freedom (critical {:.1})",
            critical_value(freedom)
        );
        // The share of non-delta samples is the pdf's integral.
        let share = non_delta as f64 / SAMPLES as f64;
        assert!(
            (share - expected_total).abs() < 0.01,
            "{name}: {share} of samples vs ∫pdf {expected_total}"
        );
    }
    if !histogram {
        return;
    }
    // The mean weight of the non-delta samples is ∫ eval over the sphere.
    let channel = |c: usize| {
        let total: f64 = expected_fractions(&|wi| bsdf.eval(wo, wi)[c]).iter().sum();
        total as f32
    };
    let albedo = Vec3::new(channel(0), channel(1), channel(2));
    let estimate = mean_weight / SAMPLES as f32;
    assert!(
        (estimate - albedo).abs().max_element() < 0.01 + 0.02 * albedo.max_element(),
        "{name}: mean weight {estimate} vs albedo {albedo}"
    );
    let _ = delta_weight;
}

fn directions() -> [Vec3; 3] {
    [
        Vec3::new(0.0, 0.0, 1.0),
        Vec3::new(0.5, 0.2, 0.84).normalize(),
        Vec3::new(-0.8, 0.3, 0.3).normalize(),
    ]
}

fn one(lobe: Lobe) -> Bsdf {
    Bsdf::new(Vec3::Z, true, [Some((1.0, lobe)), None, None])
}

#[test]
fn diffuse_samples_follow_its_density() {
    let bsdf = one(Lobe::Diffuse(Diffuse {
        reflectance: Vec3::new(0.8, 0.5, 0.2),
    }));
    for wo in directions() {
        check("diffuse", &bsdf, wo);
    }
}

#[test]
fn rough_conductor_samples_follow_its_density() {
    for alpha in [0.05f32, 0.3, 1.0] {
        let bsdf = one(Lobe::RoughConductor(RoughConductor {
            reflectance: Vec3::new(1.0, 0.8, 0.4),
            distribution: microfacet::Ggx::new(alpha),
        }));
        for wo in directions() {
            check_with(&format!("rough conductor α {alpha}"), &bsdf, wo, alpha >= 0.2);
        }
    }
}

#[test]
fn rough_dielectric_samples_follow_its_density_from_both_sides() {
    for alpha in [0.1f32, 0.3, 0.6] {
        for outside in [true, false] {
            let bsdf = Bsdf::new(
                Vec3::Z,
                outside,
                [
                    Some((
                        1.0,
                        Lobe::RoughDielectric(RoughDielectric {
                            eta: 1.5,
                            transmittance: Vec3::ONE,
                            distribution: microfacet::Ggx::new(alpha),
                        }),
                    )),
                    None,
                    None,
                ],
            );
            for wo in directions() {
                let wo = if outside { wo } else { -wo };
                check_with(
                    &format!("rough dielectric α {alpha}, outside {outside}"),
                    &bsdf,
                    wo,
                    alpha >= 0.2,
                );
            }
        }
    }
}

#[test]
fn plastic_diffuse_part_follows_its_density() {
    let bsdf = one(Lobe::Plastic(Plastic {
        diffuse: Vec3::new(0.7, 0.3, 0.1),
        eta: 1.5,
    }));
    for wo in directions() {
        check("plastic", &bsdf, wo);
    }
}

#[test]
fn rough_plastic_samples_follow_its_density() {
    let tables = CoatingTables::new(0.3, 1.5);
    let bsdf = one(Lobe::RoughPlastic(RoughPlastic {
        diffuse: Vec3::new(0.7, 0.3, 0.1),
        eta: 1.5,
        distribution: microfacet::Ggx::new(0.3),
        tables: &tables,
    }));
    for wo in directions() {
        check("rough plastic", &bsdf, wo);
    }
}

#[test]
fn a_blend_follows_the_mixture_density() {
    let tables = CoatingTables::new(0.25, 1.5);
    let bsdf = Bsdf::new(
        Vec3::Z,
        true,
        [
            Some((
                0.3,
                Lobe::RoughConductor(RoughConductor {
                    reflectance: Vec3::ONE,
                    distribution: microfacet::Ggx::new(0.2),
                }),
            )),
            Some((
                0.5,
                Lobe::RoughPlastic(RoughPlastic {
                    diffuse: Vec3::splat(0.5),
                    eta: 1.5,
                    distribution: microfacet::Ggx::new(0.25),
                    tables: &tables,
                }),
            )),
            Some((0.2, Lobe::Conductor(Conductor { reflectance: Vec3::ONE }))),
        ],
    );
    for wo in directions() {
        check("blend", &bsdf, wo);
    }
}

#[test]
fn opaque_lobes_are_two_sided() {
    let bsdf = one(Lobe::Diffuse(Diffuse { reflectance: Vec3::ONE }));
    let below = Vec3::new(0.3, 0.1, -0.9).normalize();
    let value = bsdf.eval(below, Vec3::new(-0.2, 0.4, -0.8).normalize());
    assert!(value.x > 0.0);
    assert_eq!(
        bsdf.eval(below, Vec3::new(0.0, 0.0, 1.0)),
        Vec3::ZERO,
        "no light through an opaque surface"
    );
    check("diffuse from below", &bsdf, below);
}

#[test]
fn white_furnace_albedos() {
    // A white diffuse surface reflects everything; the others at most all.
    let mut numbers = Numbers(9);
    let albedo = |bsdf: &Bsdf, wo: Vec3, numbers: &mut Numbers| {
        let mut sum = Vec3::ZERO;
        for _ in 0..100_000 {
            if let Some(s) = bsdf.sample(wo, numbers.next(), numbers.next(), (numbers.next(), numbers.next())) {
                sum += s.weight;
            }
        }
        sum / 100_000.0
    };
    let wo = Vec3::new(0.3, 0.0, 0.95).normalize();
    let white = one(Lobe::Diffuse(Diffuse { reflectance: Vec3::ONE }));
    assert!((albedo(&white, wo, &mut numbers) - Vec3::ONE).abs().max_element() < 1e-3);
    let tables = CoatingTables::new(1.0, 1.5);
    for bsdf in [
        one(Lobe::Conductor(Conductor { reflectance: Vec3::ONE })),
        one(Lobe::RoughConductor(RoughConductor {
            reflectance: Vec3::ONE,
            distribution: microfacet::Ggx::new(1.0),
        })),
        one(Lobe::Plastic(Plastic {
            diffuse: Vec3::ONE,
            eta: 1.5,
        })),
        one(Lobe::RoughPlastic(RoughPlastic {
            diffuse: Vec3::ONE,
            eta: 1.5,
            distribution: microfacet::Ggx::new(1.0),
            tables: &tables,
        })),
    ] {
        // (α = 1 loses two thirds of the light to masking and to
        // directions below the horizon: single scattering.)
        let a = albedo(&bsdf, wo, &mut numbers);
        assert!(a.max_element() <= 1.01 && a.min_element() > 0.25, "{bsdf:?}: {a}");
    }
    // Smooth glass sends everything somewhere: reflection plus transmission
    // (the transmission weight carries the 1/η² of radiance, so count directions).
    let glass = Bsdf::new(
        Vec3::Z,
        true,
        [
            Some((
                1.0,
                Lobe::Dielectric(Dielectric {
                    eta: 1.5,
                    transmittance: Vec3::ONE,
                }),
            )),
            None,
            None,
        ],
    );
    let mut through = 0;
    for _ in 0..10_000 {
        let sample = glass
            .sample(wo, numbers.next(), numbers.next(), (0.5, 0.5))
            .expect("always");
        assert!(sample.delta);
        if sample.wi.z < 0.0 {
            through += 1;
            assert!((sample.weight.x - 1.0 / 2.25).abs() < 1e-5);
        }
    }
    let expected = 1.0 - fresnel::fresnel(wo.z, 1.5).reflectance;
    assert!((through as f32 / 10_000.0 - expected).abs() < 0.02);
    let _ = warp::UNIFORM_SPHERE_PDF;
}
