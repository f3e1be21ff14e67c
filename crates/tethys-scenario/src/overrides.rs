//! Overrides for sweeps: set one numeric key by its dotted path, by editing the scenario's TOML
//! value tree and reading it back, so that an overridden scenario passes exactly the same
//! validation as a file.

use crate::error::ScenarioError;
use crate::path::{KeyPath, Segment};
use crate::raw::{ALTERNATIVES, RawScenario};
use crate::schema::Scenario;
use crate::text::suggest;
use toml::Value;

/// Largest integer that an `f64` holds exactly.
const MAX_EXACT_INTEGER: f64 = 9_007_199_254_740_992.0;

/// The paper's symbols for the timing keys: `T` is `t_end` and `Ts` is `ts`.
const ALIASES: [(&str, &str); 2] = [("timing.T", "timing.t_end"), ("timing.Ts", "timing.ts")];

/// The override path for `path` as sweep files and `--set` write it: spaces trimmed, and the
/// paper's symbols `timing.T` and `timing.Ts` read as `timing.t_end` and `timing.ts`.
///
/// ```
/// assert_eq!(tethys_scenario::canonical_path(" timing.Ts "), "timing.ts");
/// assert_eq!(tethys_scenario::canonical_path("plant.m1"), "plant.m1");
/// ```
#[must_use]
pub fn canonical_path(path: &str) -> String {
    let path = path.trim();
    ALIASES
        .iter()
        .find(|(alias, _)| *alias == path)
        .map_or_else(|| path.to_owned(), |(_, real)| (*real).to_owned())
}

impl Scenario {
    /// A copy of the scenario with the numeric key at `path` set to `value`.
    ///
    /// Paths are dotted keys with array indices from 0, as in error messages: `plant.m1`,
    /// `nominal.mass_factor`, `controllers[3].k1`, `controllers[1].surface.lp`,
    /// `disturbance.amplitude`, `initial.q0[0]`, `timing.t_end`. A key that the scenario does
    /// not spell out (a default) can be set too, if the schema has it at that place. Integral
    /// values are written as TOML integers, so integer keys (`substeps`, `l`, `p`, `seed`) work.
    /// Setting `h` replaces `substeps` (and the other way round), and `lp` replaces `l` and `p`.
    /// An index into a per-joint number that is written once (`torque_limit = 50`) splits it
    /// into one copy per joint (`[50, 50]` for two joints) first.
    ///
    /// ```
    /// use tethys_scenario::Scenario;
    /// let s = Scenario::paper().with_override("nominal.mass_factor", 0.8).unwrap();
    /// assert_eq!(s.nominal.mass_factor, Some(0.8));
    /// assert!(Scenario::paper().with_override("plant.mass", 1.0).is_err());
    /// ```
    ///
    /// # Errors
    ///
    /// [`ScenarioError::UnknownPath`] if `path` does not name a numeric key of this scenario
    /// (with the nearest valid key when one is close), otherwise the validation error of the
    /// overridden scenario (for example [`ScenarioError::Invalid`] for a value out of range).
    pub fn with_override(&self, path: &str, value: f64) -> Result<Self, ScenarioError> {
        self.with_override_value(path, number(value))
    }

    /// [`with_override`](Self::with_override) with an integer, kept exact: integer keys such as
    /// `sensor.seed` take any value up to `i64::MAX`, where an `f64` holds integers exactly only
    /// up to 2⁵³ (`--set sensor.seed=9007199254740993` must not run with …992).
    ///
    /// ```
    /// use tethys_scenario::{Scenario, SensorSpec};
    /// let noisy = Scenario::from_toml_str(tethys_scenario::examples::NOISY_SENSOR).unwrap();
    /// let s = noisy.with_override_integer("sensor.seed", 9_007_199_254_740_993).unwrap();
    /// let SensorSpec::Noisy(n) = s.sensor else { panic!() };
    /// assert_eq!(n.seed, 9_007_199_254_740_993);
    /// ```
    ///
    /// # Errors
    ///
    /// As [`with_override`](Self::with_override).
    pub fn with_override_integer(&self, path: &str, value: i64) -> Result<Self, ScenarioError> {
        self.with_override_value(path, Value::Integer(value))
    }

    fn with_override_value(&self, path: &str, value: Value) -> Result<Self, ScenarioError> {
        let unknown = |message: String| ScenarioError::UnknownPath {
            path: path.to_owned(),
            message,
        };
        let key_path = KeyPath::parse(path).map_err(&unknown)?;
        let inlined;
        let mut base = self;
        if names_plant_hydro(&key_path)
            && self
                .plant
                .urdf
                .as_ref()
                .is_some_and(|u| u.hydro_file.is_some())
        {
            inlined = self.with_hydro_file_inlined()?;
            base = &inlined;
        }
        let raw = RawScenario::from_scenario(base);
        let mut tree = Value::try_from(&raw)
            .map_err(|e| unknown(format!("the scenario cannot be written as TOML: {e}")))?;
        let joints = self.joint_count().unwrap_or(2);
        set(&mut tree, &key_path, value, joints).map_err(&unknown)?;
        let Value::Table(table) = tree else {
            return Err(unknown("the scenario is not a table".into()));
        };
        Scenario::from_value_tree(table).map_err(|e| relate(e, path, &key_path))
    }

    /// [`with_override`](Self::with_override) for several keys, applied in order.
    ///
    /// # Errors
    ///
    /// The first override's error.
    pub fn with_overrides<'a>(
        &self,
        overrides: impl IntoIterator<Item = (&'a str, f64)>,
    ) -> Result<Self, ScenarioError> {
        overrides
            .into_iter()
            .try_fold(self.clone(), |s, (path, value)| {
                s.with_override(path, value)
            })
    }
}

impl Scenario {
    /// A copy whose `plant.hydro` holds the entries of `plant.hydro_file` followed by its own, and
    /// no `hydro_file`: the same plant, written out, so that an override can reach an entry that
    /// came from the file (`plant.hydro[1].cylinders[0].drag_coeff` counts the file's entries
    /// first, in the loader's order).
    fn with_hydro_file_inlined(&self) -> Result<Self, ScenarioError> {
        let mut s = self.clone();
        if let Some(u) = s.plant.urdf.as_mut()
            && let Some(file) = u.hydro_file.take()
        {
            let mut hydro = tethys_plant::urdf::HydroDescription::from_file(&file)
                .map_err(|e| ScenarioError::invalid("plant.hydro_file", e.to_string()))?
                .hydro;
            hydro.append(&mut u.hydro);
            u.hydro = hydro;
        }
        Ok(s)
    }
}

/// Whether `path` is inside `plant.hydro`.
fn names_plant_hydro(path: &KeyPath) -> bool {
    matches!(
        path.0.as_slice(),
        [Segment::Key(a), Segment::Key(b), ..] if a == "plant" && b == "hydro"
    )
}

/// The TOML value for `v`: an integer when `v` is integral, else a float.
fn number(v: f64) -> Value {
    if v.is_finite() && v.fract() == 0.0 && v.abs() <= MAX_EXACT_INTEGER {
        #[allow(clippy::cast_possible_truncation)] // |v| ≤ 2^53 and integral
        Value::Integer(v as i64)
    } else {
        Value::Float(v)
    }
}

fn is_number(v: &Value) -> bool {
    matches!(v, Value::Integer(_) | Value::Float(_))
}

fn describe(v: &Value) -> &'static str {
    match v {
        Value::Table(_) => "a table",
        Value::Array(_) => "an array",
        Value::String(_) => "a string",
        Value::Boolean(_) => "a boolean",
        Value::Datetime(_) => "a date",
        Value::Integer(_) | Value::Float(_) => "a number",
    }
}

fn is_numbers(v: &Value) -> bool {
    match v {
        Value::Array(a) => a.iter().all(is_number),
        other => is_number(other),
    }
}

/// `"; did you mean `x`?"` among the keys of `t`, or nothing.
fn hint_among(t: &toml::Table, key: &str) -> String {
    then_did_you_mean(suggest(key, t.keys().map(String::as_str)))
}

/// `"; did you mean `x`?"` for a suggestion `x`, or nothing (an override's message goes on
/// after a `;`, where [`did_you_mean`](crate::text::did_you_mean) ends a sentence).
fn then_did_you_mean(suggestion: Option<&str>) -> String {
    suggestion.map_or_else(String::new, |s| format!("; did you mean `{s}`?"))
}

/// Sets the number at `path` (a per-joint number written once becomes `joints` copies first).
fn set(tree: &mut Value, path: &KeyPath, value: Value, joints: usize) -> Result<(), String> {
    let segments = &path.0;
    let Some((last, parents)) = segments.split_last() else {
        return Err("the path is empty".into());
    };
    let mut current = tree;
    let mut walked = KeyPath::root();
    for (i, segment) in parents.iter().enumerate() {
        let next_is_index = matches!(segments.get(i + 1), Some(Segment::Index(_)));
        current = match segment {
            Segment::Key(key) => {
                let here = walked.render();
                let Value::Table(t) = current else {
                    return Err(format!("`{here}` is {}, not a table", describe(current)));
                };
                if !t.contains_key(key) {
                    if next_is_index {
                        return Err(format!(
                            "there is no array `{}`{}",
                            walked.key(key).render(),
                            hint_among(t, key)
                        ));
                    }
                    t.insert(key.clone(), Value::Table(toml::Table::new()));
                }
                walked = walked.key(key);
                t.get_mut(key).ok_or_else(|| format!("no key `{key}`"))?
            }
            Segment::Index(n) => {
                let here = walked.render();
                let Value::Array(a) = current else {
                    return Err(format!("`{here}` is {}, not an array", describe(current)));
                };
                let len = a.len();
                walked = walked.index(*n);
                a.get_mut(*n)
                    .ok_or_else(|| format!("`{here}` has {len} entries (indices from 0)"))?
            }
        };
    }
    match last {
        Segment::Key(key) => {
            let Value::Table(t) = current else {
                return Err(format!(
                    "`{}` is {}, not a table",
                    walked.render(),
                    describe(current)
                ));
            };
            match t.get(key) {
                None => {}
                Some(v) if is_numbers(v) => {}
                Some(v) => {
                    return Err(format!(
                        "`{}` is {}, not a number",
                        walked.key(key).render(),
                        describe(v)
                    ));
                }
            };
            for (k, others) in ALTERNATIVES {
                if k == key {
                    for other in *others {
                        t.remove(*other);
                    }
                }
            }
            t.insert(key.clone(), value);
            Ok(())
        }
        Segment::Index(n) => {
            // A per-joint value written once (`50`) becomes `[50, 50, …]`, one per joint.
            if is_number(current) {
                let v = current.clone();
                *current = Value::Array(vec![v; joints.max(1)]);
            }
            let here = walked.render();
            let Value::Array(a) = current else {
                return Err(format!("`{here}` is {}, not an array", describe(current)));
            };
            let len = a.len();
            let slot = a
                .get_mut(*n)
                .ok_or_else(|| format!("`{here}` has {len} entries (indices from 0)"))?;
            if !is_number(slot) {
                return Err(format!("`{here}[{n}]` is {}, not a number", describe(slot)));
            }
            *slot = value;
            Ok(())
        }
    }
}

/// Relates an error of the overridden scenario to the override. The scenario was valid before,
/// so an unknown key can only be the one the override added.
fn relate(e: ScenarioError, path: &str, key_path: &KeyPath) -> ScenarioError {
    let e = e.relocated(None);
    match e {
        ScenarioError::UnknownKey {
            path: error_path,
            reason: Some(reason),
            suggestion,
            ..
        } => {
            // A key of another kind, found with its full path.
            let leaf = error_path.rsplit('.').next().unwrap_or_default().to_owned();
            ScenarioError::UnknownPath {
                path: path.to_owned(),
                message: format!(
                    "`{leaf}` is not a key here: {reason}{}",
                    then_did_you_mean(suggestion.as_deref())
                ),
            }
        }
        ScenarioError::UnknownKey {
            path: error_path,
            expected,
            ..
        } => {
            // Serde's error from the value tree: the key's name without its table.
            let key = error_path.rsplit('.').next().unwrap_or_default().to_owned();
            let at = key_path
                .0
                .iter()
                .position(|s| *s == Segment::Key(key.clone()))
                .unwrap_or(key_path.0.len().saturating_sub(1));
            let parent = KeyPath(key_path.0[..at].to_vec());
            let message = match parent.render().as_str() {
                "" => format!("`{key}` is not a top-level key"),
                p => format!("`{key}` is not a key of `{p}`"),
            };
            let suggestion =
                suggest(&key, expected.iter().map(String::as_str)).map(|s| parent.key(s).render());
            ScenarioError::UnknownPath {
                path: path.to_owned(),
                message: format!("{message}{}", then_did_you_mean(suggestion.as_deref())),
            }
        }
        ScenarioError::WrongType {
            path: p,
            line,
            column,
            message,
        } if p.is_empty() => ScenarioError::WrongType {
            path: path.to_owned(),
            line,
            column,
            message,
        },
        other => other,
    }
}
