//! `--light` parsing: the issue's examples, defaults, round trips and one-line errors.

use super::*;

fn parse(s: &str) -> Light {
    s.parse().unwrap_or_else(|e| panic!("{s}: {e}"))
}

fn error(s: &str) -> String {
    match s.parse::<Light>() {
        Ok(light) => panic!("{s} parsed as {light:?}"),
        Err(e) => e,
    }
}

#[test]
fn the_issues_examples_parse() {
    assert_eq!(
        parse("directional:dir=1,-1,-1"),
        Light::directional(Vec3::new(1.0, -1.0, -1.0))
    );
    assert_eq!(
        parse("point:pos=2,2,3:atten=1,0.09,0.032").kind,
        LightKind::Point {
            position: Vec3::new(2.0, 2.0, 3.0),
            attenuation: Attenuation {
                constant: 1.0,
                linear: 0.09,
                quadratic: 0.032
            },
        }
    );
    assert_eq!(
        parse("spot:pos=0,0,3:dir=0,0,-1:cone=12.5,17.5").kind,
        LightKind::Spot {
            position: Vec3::new(0.0, 0.0, 3.0),
            direction: -Vec3::Z,
            inner_deg: 12.5,
            outer_deg: 17.5,
            attenuation: Attenuation::default(),
        }
    );
    assert_eq!(
        parse("area:pos=0,2,2:normal=0,-1,-1:size=1,0.5").kind,
        LightKind::Area {
            position: Vec3::new(0.0, 2.0, 2.0),
            normal: Vec3::new(0.0, -1.0, -1.0),
            size: Vec2::new(1.0, 0.5),
            attenuation: Attenuation::default(),
        }
    );
}

#[test]
fn colour_defaults_and_aliases() {
    assert_eq!(parse("point:pos=0,0,3").colour, Vec3::ONE);
    assert_eq!(
        parse("point:pos=0,0,3:colour=1,0.5,0").colour,
        Vec3::new(1.0, 0.5, 0.0)
    );
    assert_eq!(parse("point:color=0,0,1:pos=0,0,3").colour, Vec3::Z);
    let spot = parse("spot:pos=0,0,3:dir=0,0,-1");
    assert!(matches!(
        spot.kind,
        LightKind::Spot {
            inner_deg: 12.5,
            outer_deg: 17.5,
            ..
        }
    ));
    // Spaces around fields are forgiven.
    assert_eq!(
        parse("point: pos = 0,0,3 ").kind,
        parse("point:pos=0,0,3").kind
    );
}

#[test]
fn display_round_trips() {
    for s in [
        "directional:dir=1,-1,-1:colour=0.2,0.3,0.4",
        "point:pos=2,2,3:atten=1,0.09,0.032",
        "spot:pos=0,0,3:dir=0,0,-1:cone=10,20:colour=1,1,0",
        "area:pos=0,2,2:normal=0,-1,-1:size=1,0.5:atten=0,0,1",
    ] {
        let light = parse(s);
        assert_eq!(parse(&light.to_string()), light, "{s} → {light}");
    }
}

#[test]
fn errors_name_the_field_and_what_is_allowed() {
    let cases = [
        ("", "kind one of directional, point, spot, area"),
        (
            "torch:pos=0,0,1",
            "unknown light kind 'torch': allowed are directional, point, spot, area",
        ),
        ("point", "missing pos=X,Y,Z"),
        ("point:pos=1,2", "field 'pos' needs X,Y,Z (3 numbers"),
        ("point:pos=1,2,x", "got '1,2,x'"),
        (
            "point:pos=0,0,3:dir=0,0,-1",
            "unknown field 'dir': allowed are pos, atten, colour",
        ),
        ("point:pos=0,0,3:pos=0,0,4", "field 'pos' is given twice"),
        (
            "point:pos=0,0,3:atten",
            "expected key=value after ':', got 'atten'",
        ),
        (
            "point:pos=0,0,3:atten=0,0,0",
            "field 'atten' needs c,l,q ≥ 0, not all 0",
        ),
        (
            "point:pos=0,0,3:atten=1,-1,0",
            "field 'atten' needs c,l,q ≥ 0",
        ),
        ("point:pos=inf,0,3", "field 'pos' must be finite numbers"),
        (
            "point:pos=0,0,3:colour=1,-1,0",
            "field 'colour' needs r,g,b ≥ 0",
        ),
        (
            "directional:dir=0,0,0",
            "field 'dir' must not be the zero vector",
        ),
        ("spot:pos=0,0,3", "missing dir=X,Y,Z"),
        (
            "spot:pos=0,0,3:dir=0,0,-1:cone=20,10",
            "0 ≤ inner ≤ outer < 90",
        ),
        (
            "spot:pos=0,0,3:dir=0,0,-1:cone=10,90",
            "0 ≤ inner ≤ outer < 90",
        ),
        (
            "spot:pos=0,0,3:dir=0,0,-1:cone=10",
            "field 'cone' needs INNER,OUTER (2 numbers",
        ),
        ("area:pos=0,2,2:normal=0,-1,-1", "missing size=W,H"),
        (
            "area:pos=0,2,2:normal=0,0,0:size=1,1",
            "field 'normal' must not be the zero vector",
        ),
        (
            "area:pos=0,2,2:normal=0,-1,-1:size=1,0",
            "field 'size' needs w,h > 0",
        ),
    ];
    for (input, expected) in cases {
        let message = error(input);
        assert!(
            message.contains(expected),
            "{input}: '{message}' lacks '{expected}'"
        );
        assert!(
            !message.contains('\n'),
            "{input}: message is more than one line"
        );
    }
}
