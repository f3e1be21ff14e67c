//! Per-sample traces: the CSV format of NOTES 24 and a hash of every recorded bit.

use crate::recorder::Recorder;
use crate::sample::Sample;
use core::fmt::Write as _;
use std::io;
use tethys_core::Vector;

/// `true` if every joint's `q_d` is the same, bit for bit, in every sample (the paper's
/// scenario, `q_d1 = q_d2`). Vacuously `true` for no samples.
#[must_use]
pub fn has_shared_reference<const N: usize>(samples: &[Sample<N>]) -> bool {
    samples.iter().all(|s| {
        let mut joints = s.reference.q.iter();
        match joints.next() {
            Some(first) => joints.all(|q| q.to_bits() == first.to_bits()),
            None => true,
        }
    })
}

/// The names of the controller states that NOTES 24 gives columns of their own, `al` and `be`:
/// CNFT-ASTA's adaptive gains `α` and `β`.
const NOTES_24_STATES: [&str; 2] = ["alpha", "beta"];

/// The controller's named states other than `alpha` and `beta`, which a trace writes after the
/// columns of NOTES 24 (none for the paper's controllers), as named in the first sample.
fn extra_states<const N: usize>(samples: &[Sample<N>]) -> impl Iterator<Item = &'static str> {
    crate::state_names(samples)
        .iter()
        .copied()
        .filter(|name| !NOTES_24_STATES.contains(name))
}

/// The CSV header of a trace (NOTES 24), without the line end:
/// `t,q1..qN,dq1..dqN,<qd>,e1..eN,u1..uN,s1..sN,dhat1..dhatN,dtrue1..dtrueN,al1..alN,be1..beN`,
/// where `<qd>` is the single column `qd` if `shared_reference`, and `qd1..qdN` otherwise; then
/// `<name>1..<name>N` for each of `extra_states`, the controller's other named states.
///
/// ```
/// assert_eq!(
///     tethys_sim::trace_header::<2>(true, &[]),
///     "t,q1,q2,dq1,dq2,qd,e1,e2,u1,u2,s1,s2,dhat1,dhat2,dtrue1,dtrue2,al1,al2,be1,be2"
/// );
/// assert!(tethys_sim::trace_header::<1>(false, &["integral"]).ends_with(",al1,be1,integral1"));
/// ```
#[must_use]
pub fn trace_header<const N: usize>(shared_reference: bool, extra_states: &[&str]) -> String {
    let mut header = String::from("t");
    let group = |header: &mut String, name: &str| {
        for i in 1..=N {
            let _ = write!(header, ",{name}{i}");
        }
    };
    group(&mut header, "q");
    group(&mut header, "dq");
    if shared_reference {
        header.push_str(",qd");
    } else {
        group(&mut header, "qd");
    }
    for name in ["e", "u", "s", "dhat", "dtrue", "al", "be"]
        .iter()
        .chain(extra_states)
    {
        group(&mut header, name);
    }
    header
}

/// Writes `samples` as a CSV trace (NOTES 24): the header of [`trace_header`], with the single
/// `qd` column when [`has_shared_reference`], then one line per sample.
///
/// Columns: `t` = `t_k`; `q`, `dq` = the true state; `qd` = the reference `q_d`; `e = q − q_d`;
/// `u` = `τ_k`, held on `[t_k, t_{k+1})`; `s` = the controller's sliding variable; `dhat` = the
/// `Δ̂` used at `t_k`; `dtrue` = the true lumped disturbance; `al`, `be` = the controller's named
/// states `alpha` and `beta` (CNFT-ASTA's `α`, `β` used at `t_k`); then a group for each other
/// named state of the controller ([`Telemetry::states`](tethys_controllers::Telemetry::states),
/// the names of the first sample). A quantity that does not exist (no `Δ̂`, no `α` or `β`) is
/// written as `0`. Numbers use
/// the shortest round-trip form of [`tethys_core::Number`] (`0.15`, `1e300`, `2.5e-9`), so
/// parsing a field gives back the same `f64`. An infinite value (on the sample at which a run
/// diverges, say) is `inf` or `-inf`, and a NaN is an empty field: a trace never holds `NaN`
/// (the convention of every file Tethys writes). Lines end with `\n`.
///
/// Each line is formatted into one buffer and written with one `write_all`; wrap a file in a
/// [`std::io::BufWriter`] to batch lines.
///
/// # Errors
///
/// The writer's I/O errors.
pub fn write_trace_csv<W: io::Write, const N: usize>(
    mut w: W,
    samples: &[Sample<N>],
) -> io::Result<()> {
    let shared = has_shared_reference(samples);
    let extras: Vec<&str> = extra_states(samples).collect();
    let mut line = trace_header::<N>(shared, &extras);
    line.push('\n');
    w.write_all(line.as_bytes())?;
    for s in samples {
        line.clear();
        if !s.t.is_nan() {
            let _ = write!(line, "{}", tethys_core::Number(s.t));
        }
        push_all(&mut line, &s.state.q);
        push_all(&mut line, &s.state.qd);
        if shared {
            let qd = s.reference.q.iter().next().copied().unwrap_or(0.0);
            push(&mut line, qd);
        } else {
            push_all(&mut line, &s.reference.q);
        }
        push_all(&mut line, &(s.state.q - s.reference.q));
        push_all(&mut line, &s.tau);
        push_all(&mut line, &s.telemetry.s);
        push_optional(&mut line, s.dhat.as_ref());
        push_all(&mut line, &s.dtrue);
        for name in NOTES_24_STATES.iter().chain(&extras) {
            push_optional(&mut line, s.telemetry.states.get(name).as_ref());
        }
        line.push('\n');
        w.write_all(line.as_bytes())?;
    }
    w.flush()
}

/// `,x`, with `inf`, `-inf`, and `,` alone for a NaN.
fn push(line: &mut String, x: f64) {
    line.push(',');
    if !x.is_nan() {
        let _ = write!(line, "{}", tethys_core::Number(x));
    }
}

fn push_all<const N: usize>(line: &mut String, v: &Vector<N>) {
    for x in v.iter() {
        push(line, *x);
    }
}

fn push_optional<const N: usize>(line: &mut String, v: Option<&Vector<N>>) {
    match v {
        Some(v) => push_all(line, v),
        None => {
            for _ in 0..N {
                line.push_str(",0");
            }
        }
    }
}

/// A [`Recorder`] that hashes every recorded sample with 64-bit FNV-1a, for golden files.
///
/// Per sample, in this order, it hashes the little-endian bytes of: `k`; then the `to_bits` of
/// `t`, `state.q`, `state.qd`, `measured.q`, `measured.qd`, `reference.q`, `reference.qd`,
/// `reference.qdd`, `tau`, `telemetry.s`, `telemetry.tau_eq`, `telemetry.tau_re`; then for each
/// of the named states `alpha` and `beta` and of `dhat` one byte (0 if absent, 1 if present)
/// followed by the values if present; then `dtrue` and `tau_ext`; then, for each other named
/// state, its name's bytes, a 0 byte and its values (nothing for the paper's controllers). Any
/// change of any recorded bit changes the hash (with overwhelming probability). Allocation-free.
///
/// ```
/// use tethys_sim::TraceHash;
/// assert_eq!(TraceHash::new().value(), 0xcbf2_9ce4_8422_2325); // the FNV offset basis
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct TraceHash {
    state: u64,
    samples: u64,
}

impl TraceHash {
    const OFFSET_BASIS: u64 = 0xcbf2_9ce4_8422_2325;
    const PRIME: u64 = 0x0000_0100_0000_01b3;

    /// An empty hash.
    #[must_use]
    pub const fn new() -> Self {
        Self {
            state: Self::OFFSET_BASIS,
            samples: 0,
        }
    }

    /// The hash of everything recorded so far.
    #[must_use]
    pub fn value(&self) -> u64 {
        self.state
    }

    /// The number of samples hashed.
    #[must_use]
    pub fn samples(&self) -> u64 {
        self.samples
    }

    fn bytes(&mut self, bytes: &[u8]) {
        for b in bytes {
            self.state ^= u64::from(*b);
            self.state = self.state.wrapping_mul(Self::PRIME);
        }
    }

    fn vector<const N: usize>(&mut self, v: &Vector<N>) {
        for x in v.iter() {
            self.bytes(&x.to_bits().to_le_bytes());
        }
    }

    fn optional<const N: usize>(&mut self, v: Option<&Vector<N>>) {
        match v {
            Some(v) => {
                self.bytes(&[1]);
                self.vector(v);
            }
            None => self.bytes(&[0]),
        }
    }
}

impl Default for TraceHash {
    fn default() -> Self {
        Self::new()
    }
}

impl<const N: usize> Recorder<N> for TraceHash {
    fn record(&mut self, s: &Sample<N>) {
        self.samples += 1;
        self.bytes(&s.k.to_le_bytes());
        self.bytes(&s.t.to_bits().to_le_bytes());
        for v in [
            &s.state.q,
            &s.state.qd,
            &s.measured.q,
            &s.measured.qd,
            &s.reference.q,
            &s.reference.qd,
            &s.reference.qdd,
            &s.tau,
            &s.telemetry.s,
            &s.telemetry.tau_eq,
            &s.telemetry.tau_re,
        ] {
            self.vector(v);
        }
        let states = &s.telemetry.states;
        for name in NOTES_24_STATES {
            self.optional(states.get(name).as_ref());
        }
        self.optional(s.dhat.as_ref());
        self.vector(&s.dtrue);
        self.vector(&s.tau_ext);
        for (name, value) in states.iter() {
            if !NOTES_24_STATES.contains(&name) {
                self.bytes(name.as_bytes());
                self.bytes(&[0]);
                self.vector(&value);
            }
        }
    }
}

#[cfg(test)]
mod tests;
