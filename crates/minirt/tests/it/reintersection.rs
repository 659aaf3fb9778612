//! Secondary rays started with `offset_origin` must not hit their own surface
//! again at t ≈ 0 (shadow acne, speckled reflections). Seeded property test
//! over every shape kind, small and large sizes, near the origin and at
//! coordinates up to ±10⁴: for random rays that hit a shape from outside, the
//! mirror ray and rays towards random lights on the normal's side must miss
//! that shape entirely (all shapes are convex or flat), and mirror rays
//! inside a sphere must travel about a chord before hitting it again.

use glam::Vec3;
use minirt::geometry::{offset_origin, Cone, Cylinder, Hit, Plane, Ray, Shape, Sphere, Square, Triangle};

use crate::common::Rng;

impl Rng {
    /// A size spread over four decades, 0.05 to 500.
    fn size(&mut self) -> f32 {
        0.05 * 10f32.powf(self.range(0.0, 4.0))
    }
}

/// A random shape of random kind and size at `center`.
fn random_shape(rng: &mut Rng, kind: u64, center: Vec3) -> Shape {
    let size = rng.size();
    match kind {
        0 => Shape::Sphere(Sphere::new(center, size)),
        1 => Shape::Plane(Plane::new(center, rng.unit())),
        2 => Shape::Cylinder(Cylinder::new(
            center,
            rng.unit(),
            size * rng.range(0.2, 1.0),
            size * rng.range(0.2, 3.0),
        )),
        3 => Shape::Cone(Cone::new(
            center,
            rng.unit(),
            size * rng.range(0.2, 1.0),
            size * rng.range(0.2, 3.0),
        )),
        4 => loop {
            let (a, b, c) = (rng.point(size), rng.point(size), rng.point(size));
            if (b - a).cross(c - a).length() > 0.05 * size * size {
                break Shape::Triangle(Triangle::new(center + a, center + b, center + c));
            }
        },
        _ => Shape::Square(Square::new(center, rng.unit(), size)),
    }
}

/// A center near the origin (half the time) or anywhere within ±10⁴.
fn random_center(rng: &mut Rng) -> Vec3 {
    if rng.next_u64() % 2 == 0 {
        rng.point(10.0)
    } else {
        rng.point(1.0e4)
    }
}

/// A ray from outside the shape aimed at a random point of its bounds (or,
/// for planes, at a point near the plane's point).
fn ray_from_outside(rng: &mut Rng, shape: &Shape, center: Vec3) -> Ray {
    let (target, reach) = match shape.bounds() {
        Some(bounds) => {
            let target = bounds.min
                + (bounds.max - bounds.min) * Vec3::new(rng.range(0.0, 1.0), rng.range(0.0, 1.0), rng.range(0.0, 1.0));
            (target, bounds.extent().length())
        }
        None => (center + rng.point(5.0), 10.0),
    };
    let direction = rng.unit();
    Ray {
        origin: target - direction * (reach * rng.range(1.5, 20.0) + 1.0),
        direction,
    }
}

/// Mirror of `direction` about the unit `normal`.
fn reflect(direction: Vec3, normal: Vec3) -> Vec3 {
    (direction - normal * (2.0 * direction.dot(normal))).normalize()
}

#[test]
fn rays_leaving_a_surface_do_not_hit_it_again() {
    let mut rng = Rng(42);
    let mut failures = Vec::new();
    let mut tested = 0;
    for case in 0..60_000u64 {
        let kind = case % 6;
        let center = random_center(&mut rng);
        let shape = random_shape(&mut rng, kind, center);
        let ray = ray_from_outside(&mut rng, &shape, center);
        let Some((t, part, extra)) = shape.intersect(&ray, 0.0, f32::INFINITY) else {
            continue;
        };
        let surface = shape.surface(
            &ray,
            &Hit {
                t,
                shape: 0,
                primitive: 0,
                part,
                extra,
            },
        );
        if shape.bounds().is_some_and(|bounds| !bounds.contains(surface.point)) {
            failures.push(format!("hit point {:?} outside the bounds of {shape:?}", surface.point));
        }
        if (surface.normal.length() - 1.0).abs() > 1e-4 {
            failures.push(format!("normal {:?} of {shape:?} is not unit length", surface.normal));
        }
        // The side the ray came from. A ray that grazes the surface has
        // none f32 can tell: started 1000 units away at coordinates near 10⁴,
        // its position is known to ~10⁻⁴ across, so a ray within a few
        // milliradians of tangent to a curved side may meet it on the inside
        // of its chord (seen: a cone 5900 units out, |cos| = 3·10⁻⁴). Its
        // reflection is the ray itself; no test there.
        if surface.normal.dot(ray.direction).abs() < 5e-3 {
            continue;
        }
        let normal = if surface.normal.dot(ray.direction) > 0.0 {
            -surface.normal
        } else {
            surface.normal
        };
        let start = offset_origin(surface.point, normal);
        tested += 1;

        let mirror = Ray {
            origin: start,
            direction: reflect(ray.direction, normal),
        };
        if let Some((again, ..)) = shape.intersect(&mirror, 0.0, f32::INFINITY) {
            failures.push(format!(
                "mirror ray re-hit {shape:?} at t = {again} from {:?}",
                surface.point
            ));
        }
        // A light on the normal's side: anywhere from straight above to grazing.
        let mut towards = rng.unit();
        if towards.dot(normal) < 0.0 {
            towards -= normal * (2.0 * towards.dot(normal));
        }
        let light = start + towards * rng.size() * 10.0;
        let to_light = light - start;
        let distance = to_light.length();
        let shadow = Ray {
            origin: start,
            direction: to_light / distance,
        };
        if let Some((again, ..)) = shape.intersect(&shadow, 0.0, distance) {
            failures.push(format!(
                "shadow ray re-hit {shape:?} at t = {again} from {:?}",
                surface.point
            ));
        }
    }
    assert!(tested > 30_000, "only {tested} primary hits");
    assert!(
        failures.is_empty(),
        "{} of {tested} hits re-intersected, e.g.:\n{}",
        failures.len(),
        failures[..failures.len().min(10)].join("\n")
    );
}

#[test]
fn mirror_rays_inside_a_sphere_travel_a_chord() {
    let mut rng = Rng(7);
    let mut failures = Vec::new();
    for _ in 0..20_000 {
        let center = random_center(&mut rng);
        let radius = rng.size();
        let sphere = Shape::Sphere(Sphere::new(center, radius));
        let ray = Ray {
            origin: center + rng.unit() * radius * rng.range(0.0, 0.9),
            direction: rng.unit(),
        };
        let Some((t, part, extra)) = sphere.intersect(&ray, 0.0, f32::INFINITY) else {
            failures.push(format!("no hit from inside {sphere:?}"));
            continue;
        };
        let surface = sphere.surface(
            &ray,
            &Hit {
                t,
                shape: 0,
                primitive: 0,
                part,
                extra,
            },
        );
        let inward = -surface.normal;
        let mirror = Ray {
            origin: offset_origin(surface.point, inward),
            direction: reflect(ray.direction, inward),
        };
        let chord = 2.0 * radius * mirror.direction.dot(inward);
        if chord < 1e-3 * radius.max(center.abs().max_element()) {
            continue; // grazing: the legitimate next hit is itself near t = 0
        }
        match sphere.intersect(&mirror, 0.0, f32::INFINITY) {
            Some((again, ..)) if again > 0.5 * chord => {}
            other => failures.push(format!("{sphere:?}: chord {chord}, next hit {other:?}")),
        }
    }
    assert!(
        failures.is_empty(),
        "{} failures, e.g.:\n{}",
        failures.len(),
        failures[..failures.len().min(10)].join("\n")
    );
}
