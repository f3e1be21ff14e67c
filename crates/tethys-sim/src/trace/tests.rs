//! Tests of the CSV trace and of the trace hash.

use super::{TraceHash, has_shared_reference, trace_header, write_trace_csv};
use crate::{Recorder, Sample};
use proptest::prelude::*;
use tethys_controllers::{NamedStates, Telemetry};
use tethys_core::{JointState, Reference, Vector};

fn sample(k: u64, qd: Vector<2>, with_extras: bool) -> Sample<2> {
    let t = 0.01 * k as f64;
    Sample {
        k,
        t,
        state: JointState::new(
            Vector::<2>::new(0.15, -0.1 / 3.0),
            Vector::<2>::new(1e-300, -2.5),
        ),
        measured: JointState::zeros(),
        reference: Reference::new(qd, Vector::<2>::new(0.5, 0.5), Vector::zeros()),
        tau: Vector::<2>::new(123.456, -7.0e-12),
        telemetry: Telemetry {
            s: Vector::<2>::new(0.25, -0.75),
            tau_eq: Vector::zeros(),
            tau_re: Vector::zeros(),
            states: if with_extras {
                NamedStates::new(
                    &["alpha", "beta"],
                    [Vector::<2>::new(0.5, 0.6), Vector::<2>::new(0.7, 0.8)],
                )
            } else {
                NamedStates::none()
            },
        },
        dhat: with_extras.then(|| Vector::<2>::new(1.0 / 3.0, 2.0)),
        dtrue: Vector::<2>::new(std::f64::consts::PI, -1.0),
        tau_ext: Vector::zeros(),
    }
}

fn parse(csv: &str) -> (Vec<String>, Vec<Vec<f64>>) {
    let mut lines = csv.lines();
    let header = lines
        .next()
        .unwrap()
        .split(',')
        .map(str::to_owned)
        .collect();
    let rows = lines
        .map(|l| l.split(',').map(|f| f.parse::<f64>().unwrap()).collect())
        .collect();
    (header, rows)
}

#[test]
fn header_for_two_joints_with_a_shared_reference() {
    assert_eq!(
        trace_header::<2>(true, &[]),
        "t,q1,q2,dq1,dq2,qd,e1,e2,u1,u2,s1,s2,dhat1,dhat2,dtrue1,dtrue2,al1,al2,be1,be2"
    );
    let samples = [sample(0, Vector::from_element(0.2), true)];
    let mut out = Vec::new();
    write_trace_csv(&mut out, &samples).unwrap();
    let text = String::from_utf8(out).unwrap();
    assert!(text.starts_with(
        "t,q1,q2,dq1,dq2,qd,e1,e2,u1,u2,s1,s2,dhat1,dhat2,dtrue1,dtrue2,al1,al2,be1,be2\n"
    ));
}

#[test]
fn header_for_two_joints_with_distinct_references() {
    assert_eq!(
        trace_header::<2>(false, &[]),
        "t,q1,q2,dq1,dq2,qd1,qd2,e1,e2,u1,u2,s1,s2,dhat1,dhat2,dtrue1,dtrue2,al1,al2,be1,be2"
    );
    // One sample whose joints differ is enough to switch to qd1, qd2.
    let samples = [
        sample(0, Vector::from_element(0.2), true),
        sample(1, Vector::<2>::new(0.2, 0.3), true),
    ];
    assert!(!has_shared_reference(&samples));
    assert!(has_shared_reference(&samples[..1]));
    let mut out = Vec::new();
    write_trace_csv(&mut out, &samples).unwrap();
    let (header, rows) = parse(&String::from_utf8(out).unwrap());
    assert_eq!(header.join(","), trace_header::<2>(false, &[]));
    assert_eq!(rows[1][5..7], [0.2, 0.3]);
}

#[test]
fn a_row_round_trips_bit_for_bit() {
    let s = sample(7, Vector::from_element(0.1 + 0.2), true);
    let mut out = Vec::new();
    write_trace_csv(&mut out, &[s]).unwrap();
    let (header, rows) = parse(&String::from_utf8(out).unwrap());
    assert_eq!(rows.len(), 1);
    let row = &rows[0];
    assert_eq!(row.len(), header.len());
    let col = |name: &str| row[header.iter().position(|h| h == name).unwrap()];
    let e = s.state.q - s.reference.q;
    let expected = [
        ("t", s.t),
        ("q1", s.state.q[0]),
        ("q2", s.state.q[1]),
        ("dq1", s.state.qd[0]),
        ("dq2", s.state.qd[1]),
        ("qd", s.reference.q[0]),
        ("e1", e[0]),
        ("e2", e[1]),
        ("u1", s.tau[0]),
        ("u2", s.tau[1]),
        ("s1", 0.25),
        ("s2", -0.75),
        ("dhat1", 1.0 / 3.0),
        ("dhat2", 2.0),
        ("dtrue1", std::f64::consts::PI),
        ("dtrue2", -1.0),
        ("al1", 0.5),
        ("al2", 0.6),
        ("be1", 0.7),
        ("be2", 0.8),
    ];
    for (name, value) in expected {
        assert_eq!(col(name).to_bits(), value.to_bits(), "column {name}");
    }
}

#[test]
fn missing_quantities_are_written_as_zero() {
    let s = sample(0, Vector::from_element(0.0), false);
    let mut out = Vec::new();
    write_trace_csv(&mut out, &[s]).unwrap();
    let (header, rows) = parse(&String::from_utf8(out).unwrap());
    for name in ["dhat1", "dhat2", "al1", "al2", "be1", "be2"] {
        let i = header.iter().position(|h| h == name).unwrap();
        assert_eq!(rows[0][i], 0.0, "column {name}");
    }
}

#[test]
fn trace_hash_sees_every_bit() {
    let a = sample(3, Vector::from_element(0.2), true);
    let mut b = a;
    b.tau_ext[1] = f64::from_bits(b.tau_ext[1].to_bits() ^ 1);
    let mut c = a;
    c.dhat = None;
    let hash = |s: &Sample<2>| {
        let mut h = TraceHash::new();
        h.record(s);
        assert_eq!(h.samples(), 1);
        h.value()
    };
    assert_eq!(hash(&a), hash(&a));
    assert_ne!(hash(&a), hash(&b));
    assert_ne!(hash(&a), hash(&c));
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(128))]

    /// Law: every finite f64 written to the trace parses back to the same bits.
    #[test]
    fn written_numbers_parse_back(q1 in proptest::num::f64::NORMAL | proptest::num::f64::SUBNORMAL | proptest::num::f64::ZERO) {
        let mut s = sample(1, Vector::from_element(0.0), false);
        s.state.q[0] = q1;
        let mut out = Vec::new();
        write_trace_csv(&mut out, &[s]).unwrap();
        let (_, rows) = parse(&String::from_utf8(out).unwrap());
        prop_assert_eq!(rows[0][1].to_bits(), q1.to_bits());
    }
}

/// Issue 16, cases 2 and 7: a NaN is an empty field (never `NaN`), an infinity `inf`, and very
/// large or small numbers are written in exponent form, not as 300-digit decimals; all still
/// parse back to the same `f64`.
#[test]
fn non_finite_values_are_empty_fields_and_large_ones_short() {
    let mut s = sample(3, Vector::from_element(0.2), true);
    s.dtrue = Vector::<2>::new(f64::NAN, f64::NEG_INFINITY);
    s.tau = Vector::<2>::new(1e300, -2.5e-9);
    let mut out = Vec::new();
    write_trace_csv(&mut out, &[s]).unwrap();
    let text = String::from_utf8(out).unwrap();
    assert!(!text.contains("NaN"), "{text}");
    let row: Vec<&str> = text.lines().nth(1).unwrap().split(',').collect();
    let header: Vec<&str> = text.lines().next().unwrap().split(',').collect();
    let field = |name: &str| row[header.iter().position(|h| *h == name).unwrap()];
    assert_eq!(field("dtrue1"), "");
    assert_eq!(field("dtrue2"), "-inf");
    assert_eq!(field("dtrue2").parse::<f64>().unwrap(), f64::NEG_INFINITY);
    assert_eq!(field("u1"), "1e300");
    assert_eq!(field("u2"), "-2.5e-9");
    assert_eq!(field("u1").parse::<f64>().unwrap(), 1e300);
    assert_eq!(field("dq1").parse::<f64>().unwrap(), 1e-300);
    assert_eq!(field("t"), "0.03");
    assert_eq!(row.len(), header.len());
}

/// A controller's named states other than `alpha` and `beta` get columns of their own after
/// those of NOTES 24, and enter the hash; `al`, `be` are then 0.
#[test]
fn other_named_states_follow_the_notes_24_columns() {
    let mut s = sample(2, Vector::from_element(0.0), false);
    s.telemetry.states = NamedStates::new(
        &["integral", "gamma"],
        [Vector::<2>::new(1.5, -2.5), Vector::<2>::new(0.0, 4.0)],
    );
    let mut out = Vec::new();
    write_trace_csv(&mut out, &[s]).unwrap();
    let (header, rows) = parse(&String::from_utf8(out).unwrap());
    assert_eq!(
        header.join(","),
        trace_header::<2>(true, &["integral", "gamma"])
    );
    assert_eq!(
        header[header.len() - 8..],
        [
            "al1",
            "al2",
            "be1",
            "be2",
            "integral1",
            "integral2",
            "gamma1",
            "gamma2"
        ]
    );
    assert_eq!(
        rows[0][rows[0].len() - 8..],
        [0.0, 0.0, 0.0, 0.0, 1.5, -2.5, 0.0, 4.0]
    );

    let hash = |s: &Sample<2>| {
        let mut h = TraceHash::new();
        h.record(s);
        h.value()
    };
    let mut renamed = s;
    renamed.telemetry.states = NamedStates::new(
        &["integral", "delta"],
        [Vector::<2>::new(1.5, -2.5), Vector::<2>::new(0.0, 4.0)],
    );
    let mut changed = s;
    changed.telemetry.states = NamedStates::new(
        &["integral", "gamma"],
        [Vector::<2>::new(1.5, -2.5), Vector::<2>::new(0.0, 4.5)],
    );
    let plain = sample(2, Vector::from_element(0.0), false);
    assert_ne!(hash(&s), hash(&renamed));
    assert_ne!(hash(&s), hash(&changed));
    assert_ne!(hash(&s), hash(&plain));
}
