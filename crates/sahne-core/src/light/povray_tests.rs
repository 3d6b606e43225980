//! POV-Ray's lights against values read off POV-Ray 3.7's pictures.
//!
//! The measurements: a white plane `z = 0` (`pigment rgb 1 finish { ambient 0 diffuse 1 }`,
//! `assumed_gamma 1`) seen by an orthographic camera `right x*20 up y*20` at 201 x 1 pixels
//! (`+FN16 File_Gamma=1.0`, linear 16 bits), so pixel `i` looks at `x = -10 + (i + 1/2) 20 /
//! 201`; the light at `<0, 0, -D>` points at the origin. A pixel is the light's fraction
//! times the Lambert cosine (POV-Ray's lights do not fall off with distance).

use glam::Vec3;

use super::super::{Falloff, Light};
use super::*;
use crate::math::Rgb;
use crate::sampler::Rng;

fn pixel_x(i: u32) -> f32 {
    -10.0 + (i as f32 + 0.5) * 20.0 / 201.0
}

fn spot(radius: f32, falloff: f32, tightness: f32) -> Light {
    Light::Spot {
        position: Vec3::new(0.0, 0.0, 10.0),
        axis: -Vec3::Z,
        cos_outer: falloff.to_radians().cos(),
        cos_inner: radius.to_radians().cos(),
        intensity: Rgb::WHITE,
        tightness,
        falloff: Falloff::None,
    }
}

/// What the light brings to the plane's point under pixel `i`, times the Lambert cosine (the
/// plane faces the light along +z here).
fn lit(l: &Light, i: u32) -> f32 {
    let p = Vec3::new(pixel_x(i), 0.0, 0.0);
    l.sample(p, 0, &mut Rng::new(0, 0, 0)).map_or(0.0, |s| s.li.r * s.wi.z.max(0.0))
}

#[test]
fn a_spotlight_falls_off_and_tightens_as_povray_draws_it() {
    // `spotlight radius 20 falloff 40` at D = 10, with tightness 0 (POV-Ray's default, the
    // same picture as none given), 10 and 50: (pixel, value) read from POV-Ray's pictures
    let measured: [(f32, &[(u32, f32)]); 3] = [
        (0.0, &[(130, 0.95822), (142, 0.89781), (148, 0.79518), (154, 0.64628), (166, 0.29676)]),
        (10.0, &[(118, 0.84059), (142, 0.40146), (154, 0.18183)]),
        (50.0, &[(106, 0.91327), (112, 0.69699), (118, 0.44701)]),
    ];
    for (tightness, table) in measured {
        let l = spot(20.0, 40.0, tightness);
        for &(i, want) in table {
            let got = lit(&l, i);
            assert!((got - want).abs() < 2e-3, "tightness {tightness}, pixel {i}: {got} vs {want}");
        }
        assert_eq!(lit(&l, 190), 0.0, "outside the falloff cone");
    }
}

#[test]
fn a_cylinder_light_is_full_near_its_axis_and_fades_to_nothing_at_its_falloff() {
    let cyl = |radius, falloff, tightness| Light::Parallel {
        position: Vec3::new(0.0, 0.0, 10.0),
        to_light: Vec3::Z,
        beam: Some(Beam { radius, falloff, tightness }),
        intensity: Rgb::WHITE,
        falloff: Falloff::None,
    };
    // `cylinder radius 3 falloff 6`; `radius 2 falloff 6 tightness 10`; `radius 2 falloff 3
    // tightness 10`: (pixel, value) from POV-Ray's pictures
    let measured: [(Light, &[(u32, f32)]); 3] = [
        (cyl(3.0, 6.0, 0.0), &[(117, 1.0), (135, 0.93069), (145, 0.51119), (155, 0.08183)]),
        (cyl(2.0, 6.0, 10.0), &[(105, 0.4208), (110, 0.16312), (125, 0.00453)]),
        (cyl(2.0, 3.0, 10.0), &[(105, 0.16312), (110, 0.01778), (115, 0.00102)]),
    ];
    for (l, table) in measured {
        for &(i, want) in table {
            let got = lit(&l, i);
            assert!((got - want).abs() < 2e-3, "{l:?} pixel {i}: {got} vs {want}");
        }
        assert_eq!(lit(&l, 180), 0.0, "outside the cylinder");
    }
    // on the axis, the shadow ray ends on the light's plane, straight above
    let s = cyl(3.0, 6.0, 0.0).sample(Vec3::new(1.0, 0.0, 0.0), 0, &mut Rng::new(0, 0, 0)).unwrap();
    assert_eq!((s.point, s.wi), (Some(Vec3::new(1.0, 0.0, 10.0)), Vec3::Z));
    // behind the light's plane: dark (POV-Ray's picture of a cylinder pointing away is black)
    let behind = cyl(3.0, 6.0, 0.0).sample(Vec3::new(0.0, 0.0, 11.0), 0, &mut Rng::new(0, 0, 0));
    assert!(behind.is_none());
}

#[test]
fn a_parallel_light_fades_with_the_distance_from_its_plane() {
    // `parallel point_at <1, 0, 1>` from `<0, 0, -4>` (POV-Ray's space), `fade_distance 2
    // fade_power 2`: pixels 100, 150, 200 measured 0.40468, 0.28026, 0.20375. Here the same
    // light mirrored to the plane's side used in these tests: from (0, 0, 4) towards (1, 0, -1).
    let to_light = -Vec3::new(1.0, 0.0, -5.0).normalize();
    let l = Light::Parallel {
        position: Vec3::new(0.0, 0.0, 4.0),
        to_light,
        beam: None,
        intensity: Rgb::WHITE,
        falloff: Falloff::Fade { distance: 2.0, power: 2.0 },
    };
    for (i, want) in [(100, 0.40468), (150, 0.28026), (200, 0.20375)] {
        let got = lit(&l, i);
        assert!((got - want).abs() < 2e-3, "pixel {i}: {got} vs {want}");
    }
    // an object behind the light's plane casts no shadow: the shadow ray ends on the plane
    let p = Vec3::new(0.0, 0.0, 0.0);
    let s = l.sample(p, 0, &mut Rng::new(0, 0, 0)).unwrap();
    let q = s.point.unwrap();
    assert!((q - Vec3::new(0.0, 0.0, 4.0)).dot(to_light).abs() < 1e-5, "{q}");
    assert!((q - p).normalize().dot(to_light) > 0.99999);
}

#[test]
fn a_spotlight_fades_as_a_point_light_does() {
    let mut l = spot(80.0, 85.0, 0.0);
    if let Light::Spot { falloff, .. } = &mut l {
        *falloff = Falloff::Fade { distance: 5.0, power: 2.0 };
    }
    // at the plane's centre, 10 from the apex: 2 / (1 + (10 / 5)^2) = 0.4
    assert!((lit(&l, 100) - 0.4).abs() < 1e-5);
}

fn area(pov: AreaOptions, n: u32) -> Light {
    Light::Area {
        center: Vec3::new(0.0, 0.0, 2.0),
        u: Vec3::X * 4.0,
        v: Vec3::Y * 4.0,
        nu: n,
        nv: n,
        intensity: Rgb::WHITE,
        options: Some(Box::new(pov)),
    }
}

const PLAIN: AreaOptions = AreaOptions {
    povray: true,
    circular: false,
    orient: false,
    jitter: false,
    cone: None,
    falloff: Falloff::None,
    adaptive: None,
};

fn points(l: &Light, p: Vec3, seed: u64) -> Vec<(Vec3, f32)> {
    let mut rng = Rng::new(seed, 1, 2);
    (0..l.sample_count())
        .map(|k| {
            let s = l.sample(p, k, &mut rng).unwrap();
            (s.point.unwrap(), s.li.r)
        })
        .collect()
}

#[test]
fn a_povray_area_light_samples_its_edge_lattice_with_trapezoid_weights() {
    // POV-Ray's `area_light x*4, y*4, 3, 3` 1 above a tiny ball casts 9 shadows, whose centres
    // (the lattice through the edges) and depths (corner 1/16, edge 1/8, centre 1/4) we measured
    let l = area(PLAIN, 3);
    let pts = points(&l, Vec3::ZERO, 0);
    for (k, (q, w)) in pts.iter().enumerate() {
        let (i, j) = (k % 3, k / 3);
        let want = Vec3::new(2.0 * i as f32 - 2.0, 2.0 * j as f32 - 2.0, 2.0);
        assert!((*q - want).length() < 1e-6, "{k}: {q}");
        let edges = (i != 1) as u32 + (j != 1) as u32;
        assert_eq!(*w, [0.25, 0.125, 0.0625][edges as usize], "{k}");
    }
    // shaded from the centre: every sample looks at it, and the weights add up to the whole
    let p = Vec3::new(3.0, 1.0, 0.0);
    let wi = (Vec3::new(0.0, 0.0, 2.0) - p).normalize();
    let mut rng = Rng::new(0, 0, 0);
    let total: f32 = (0..9)
        .map(|k| l.sample(p, k, &mut rng).unwrap())
        .map(|s| {
            assert_eq!(s.wi, wi);
            s.li.r
        })
        .sum();
    assert!((total - 1.0).abs() < 1e-6);
}

#[test]
fn a_circular_area_light_puts_its_lattice_where_povray_does() {
    // POV-Ray's `area_light x*4, y*4, 4, 4 circular`: shadows measured on the circle of
    // radius 2 at atan(1/3) = 18.4 degrees from the axes, and at (0.47, 0.47)
    let l = area(AreaOptions { circular: true, ..PLAIN }, 4);
    let pts = points(&l, Vec3::ZERO, 0);
    let find = |x: f32, y: f32| {
        pts.iter().any(|(q, _)| (q.truncate() - glam::Vec2::new(x, y)).length() < 0.02)
    };
    assert!(find(1.901, 0.631) && find(-0.632, 1.911) && find(0.476, 0.476), "{pts:?}");
    assert!(find(2f32.sqrt(), 2f32.sqrt()));
    for (q, _) in &pts {
        assert!(q.truncate().length() <= 2.0 + 1e-5, "{q}");
    }
}

#[test]
fn jittered_circular_samples_stay_in_the_ellipse_and_cover_it_evenly_by_stratum() {
    // an ellipse of half-axes 2 and 1; each sample of an 8 x 8 lattice drawn 200 times
    let mut l = area(AreaOptions { circular: true, jitter: true, ..PLAIN }, 8);
    if let Light::Area { v, .. } = &mut l {
        *v = Vec3::Y * 2.0;
    }
    let mut rng = Rng::new(11, 22, 33);
    let mut bins = [[0u32; 8]; 8];
    for _ in 0..200 {
        for k in 0..64 {
            let q = l.sample(Vec3::ZERO, k, &mut rng).unwrap().point.unwrap();
            let (x, y) = (q.x / 2.0, q.y);
            assert!(x * x + y * y <= 1.0 + 1e-5, "outside the ellipse: {q}");
            // back to the square, where each sample keeps to its jittered cell
            let m = x.abs().max(y.abs());
            let (sx, sy) = if m == 0.0 {
                (0.0, 0.0)
            } else {
                (x * (x * x + y * y).sqrt() / m, y * (x * x + y * y).sqrt() / m)
            };
            let (i, j) = (k % 8, k / 8);
            let step = 2.0 / 7.0;
            assert!((sx - lattice(i, 8)).abs() <= 0.5 * step + 1e-4, "{k}: {sx}");
            assert!((sy - lattice(j, 8)).abs() <= 0.5 * step + 1e-4, "{k}: {sy}");
            // coverage of the square in 8 x 8 bins
            let b = |s: f32| (((s + 1.0) * 4.0) as usize).min(7);
            bins[b(sy)][b(sx)] += 1;
        }
    }
    // every bin of the square is reached, none holds more than three times its share (the
    // edge points, kept within the area, crowd the edge bins)
    let (lo, hi) = bins.iter().flatten().fold((u32::MAX, 0), |(a, b), &c| (a.min(c), b.max(c)));
    assert!(lo > 0 && hi < 3 * 200, "{bins:?}");
    // the same seed draws the same samples
    let a = points(&l, Vec3::ZERO, 5);
    assert_eq!(a, points(&l, Vec3::ZERO, 5));
    assert_ne!(a, points(&l, Vec3::ZERO, 6));
}

#[test]
fn an_oriented_area_light_faces_the_shaded_point() {
    let l = area(AreaOptions { circular: true, orient: true, ..PLAIN }, 5);
    for p in [Vec3::new(5.0, 0.0, 2.0), Vec3::new(1.0, -3.0, -1.0), Vec3::ZERO] {
        let n = (Vec3::new(0.0, 0.0, 2.0) - p).normalize();
        let pts = points(&l, p, 0);
        let mut far = 0.0f32;
        for (q, _) in &pts {
            let r = *q - Vec3::new(0.0, 0.0, 2.0);
            assert!(r.dot(n).abs() < 1e-5, "{p}: {q} is not across the view");
            far = far.max(r.length());
        }
        assert!((far - 2.0).abs() < 1e-5, "the disc keeps its radius: {far}");
    }
    // without orient the area stays in its own plane whatever the point
    let fixed =
        points(&area(AreaOptions { circular: true, ..PLAIN }, 5), Vec3::new(5.0, 0.0, 2.0), 0);
    assert!(fixed.iter().all(|(q, _)| (q.z - 2.0).abs() < 1e-6));
}

#[test]
fn an_area_spotlight_is_cut_by_its_cone_seen_from_the_centre_and_fades_from_it() {
    // POV-Ray: `spotlight radius 30 falloff 30.01 area_light x*4, y*4, 9, 9` 5 above the
    // plane keeps a sharp edge at 5 tan 30 = 2.887 (measured: 0.8661 at 2.89, 0 at 2.99)
    let cone = SpotCone {
        axis: -Vec3::Z,
        cos_outer: 30.01f32.to_radians().cos(),
        cos_inner: 30f32.to_radians().cos(),
        tightness: 0.0,
    };
    let fade = Falloff::Fade { distance: 5.0, power: 2.0 };
    let mut l = area(AreaOptions { cone: Some(cone), falloff: fade, ..PLAIN }, 9);
    if let Light::Area { center, .. } = &mut l {
        *center = Vec3::new(0.0, 0.0, 5.0);
    }
    let mut rng = Rng::new(0, 0, 0);
    let sum = |x: f32, rng: &mut Rng| -> f32 {
        (0..81).filter_map(|k| l.sample(Vec3::new(x, 0.0, 0.0), k, rng)).map(|s| s.li.r).sum()
    };
    assert!((sum(0.0, &mut rng) - 1.0).abs() < 1e-5, "at the fade distance");
    let d2 = 2.85f32 * 2.85 + 25.0;
    assert!((sum(2.85, &mut rng) - 2.0 / (1.0 + d2 / 25.0)).abs() < 1e-5, "faded from the centre");
    assert_eq!(sum(2.93, &mut rng), 0.0);
    // as one sample, the same
    let whole = l.sample_whole(Vec3::new(0.0, 0.0, 0.0), &mut rng).unwrap();
    assert_eq!((whole.point, whole.li), (Some(Vec3::new(0.0, 0.0, 5.0)), Rgb::WHITE));
    assert!(l.sample_whole(Vec3::new(3.0, 0.0, 0.0), &mut rng).is_none());
}

#[test]
fn sahne_s_area_model_with_options_keeps_its_cells_and_shades_each_sample_by_itself() {
    let sahne = AreaOptions { povray: false, jitter: true, ..PLAIN };
    let mut plain = area(sahne, 3);
    if let Light::Area { options, .. } = &mut plain {
        *options = None;
    }
    // jittered without other options: the plain area light's samples
    let p = Vec3::new(1.0, 0.5, 0.0);
    let (a, b) = (points(&area(sahne, 3), p, 9), points(&plain, p, 9));
    for ((qa, wa), (qb, wb)) in a.iter().zip(&b) {
        assert!((*qa - *qb).length() < 1e-5 && (wa - wb).abs() < 1e-7, "{qa} {qb}");
    }
    // not jittered: the cells' centres, each shaded from itself and faded by its own distance
    let fade = Falloff::Fade { distance: 1.0, power: 2.0 };
    let l = area(AreaOptions { povray: false, falloff: fade, ..PLAIN }, 2);
    let mut rng = Rng::new(0, 0, 0);
    for k in 0..4 {
        let s = l.sample(p, k, &mut rng).unwrap();
        let q = s.point.unwrap();
        assert_eq!((q.x.abs(), q.y.abs(), q.z), (1.0, 1.0, 2.0), "{q}");
        assert!((s.wi - (q - p).normalize()).length() < 1e-6);
        let d2 = (q - p).length_squared();
        assert!((s.li.r - 0.25 * 2.0 / (1.0 + d2)).abs() < 1e-6);
    }
}

/// Runs adaptive sampling over a lattice whose points' shadows are `shadow(i, j)`; the
/// weights and the points looked at.
fn adaptive_run(n: (u32, u32), level: u32, shadow: impl Fn(u32, u32) -> f32) -> (Vec<f32>, Rgb) {
    let a = Adaptive { n, level };
    let mut weights = vec![0.0; (n.0 * n.1) as usize];
    let mean = a.run(
        Rgb::WHITE,
        |k| Rgb::splat(shadow(k % n.0, k / n.0)),
        |k, w, _| weights[k as usize] = w,
    );
    (weights, mean)
}

#[test]
fn adaptive_sampling_split_to_single_cells_has_the_trapezoid_weights() {
    // a level as deep as the lattice splits every block: POV-Ray's full lattice
    let (w, mean) = adaptive_run((5, 9), 8, |i, _| i as f32 / 4.0);
    for j in 0..9 {
        for i in 0..5 {
            let want = weight(i, 5) * weight(j, 9);
            assert!((w[(i + 5 * j) as usize] - want).abs() < 1e-6, "{i} {j}: {w:?}");
        }
    }
    // a linear ramp's trapezoid mean is exact
    assert!((mean.r - 0.5).abs() < 1e-6, "{mean:?}");
}

#[test]
fn adaptive_sampling_stops_where_the_corners_agree_and_splits_where_they_differ() {
    // all lit: the four corners alone at level 0, the 3 x 3 lattice at level 1
    let (w, mean) = adaptive_run((17, 17), 0, |_, _| 1.0);
    assert_eq!(w.iter().filter(|&&w| w > 0.0).count(), 4);
    assert!(w.iter().filter(|&&w| w > 0.0).all(|&w| w == 0.25) && mean == Rgb::WHITE);
    let (w, _) = adaptive_run((17, 17), 1, |_, _| 1.0);
    assert_eq!(w.iter().filter(|&&w| w > 0.0).count(), 9);
    // a shadow's edge across the lattice (columns 0..=5 dark): the blocks that straddle it
    // are split down to single cells, the others not; the mean is the full lattice's
    let edge = |i: u32, _| if i <= 5 { 0.0 } else { 1.0 };
    let (w, mean) = adaptive_run((17, 17), 0, edge);
    let looked = w.iter().filter(|&&w| w > 0.0).count();
    assert!(looked > 9 && looked < 17 * 17, "{looked}");
    let (_, full) = adaptive_run((17, 17), 8, edge);
    assert!((mean.r - full.r).abs() < 1e-6, "{mean:?} vs {full:?}");
    assert!((full.r - (1.0 - 5.5 / 16.0)).abs() < 1e-6, "{full:?}");
    // a shadow smaller than a block is missed where its corners agree: POV-Ray's artefact
    let spot =
        |i: u32, j: u32| if (7..=9).contains(&i) && (7..=9).contains(&j) { 0.0 } else { 1.0 };
    assert_eq!(adaptive_run((17, 17), 0, spot).1, Rgb::WHITE);
    assert!(adaptive_run((17, 17), 3, spot).1.r < 1.0);
}

#[test]
fn adaptive_sampling_is_for_povrays_lattices_of_two_to_the_k_plus_one_points() {
    let light = |n: u32, adaptive| Light::Area {
        center: Vec3::ZERO,
        u: Vec3::X,
        v: Vec3::Z,
        nu: n,
        nv: n,
        intensity: Rgb::WHITE,
        options: Some(Box::new(AreaOptions { adaptive, ..PLAIN })),
    };
    assert!(light(17, Some(0)).adaptive().is_some() && light(3, Some(2)).adaptive().is_some());
    assert!(light(4, Some(1)).adaptive().is_none() && light(17, None).adaptive().is_none());
}
