//! Colours and line kinds: one fixed colour per controller, so that every figure of a report
//! draws the same controller the same way.

/// An sRGB colour.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Rgb(pub u8, pub u8, pub u8);

impl Rgb {
    /// Black, used for references and true signals.
    pub const BLACK: Self = Self(0, 0, 0);
    /// Controller 1 (conventional SMC): blue.
    pub const SMC: Self = Self(31, 119, 180);
    /// Controller 2 (NSM): orange.
    pub const NSM: Self = Self(255, 127, 14);
    /// Controller 3 (NFTSM): green.
    pub const NFTSM: Self = Self(44, 160, 44);
    /// The proposed controller (CNFT-ASTA): red.
    pub const PROPOSED: Self = Self(214, 39, 40);

    /// Colours for other runs, in order (purple, brown, pink, grey, olive, cyan).
    pub const OTHERS: [Self; 6] = [
        Self(148, 103, 189),
        Self(140, 86, 75),
        Self(227, 119, 194),
        Self(127, 127, 127),
        Self(188, 189, 34),
        Self(23, 190, 207),
    ];
}

/// How a curve is stroked.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum LineKind {
    /// A solid line.
    #[default]
    Solid,
    /// A dashed line (references, true signals, second joints).
    Dashed,
}

/// The colour of the run `label`, the `index`-th run of a figure.
///
/// The paper's four controllers get fixed colours whatever their position, recognised by their
/// scenario names or the paper's words (case-insensitive): `smc` / `controller 1`, `nsm` /
/// `controller 2`, `nftsm` / `controller 3`, `cnft-asta` / `proposed`. A label that *starts*
/// with one of these names followed by a space, `-`, `_` or `(` (for example
/// `nftsm+hostdo` does not, `nftsm (with HOSTDO)` does) gets the same colour. Any other label
/// gets [`Rgb::OTHERS`]`[index % 6]`.
///
/// ```
/// use tethys_plot::{Rgb, controller_color};
/// assert_eq!(controller_color("cnft-asta", 0), Rgb::PROPOSED);
/// assert_eq!(controller_color("Controller 1", 3), Rgb::SMC);
/// assert_eq!(controller_color("mine", 1), Rgb::OTHERS[1]);
/// ```
#[must_use]
pub fn controller_color(label: &str, index: usize) -> Rgb {
    let lower = label.trim().to_ascii_lowercase();
    let known: [(&[&str], Rgb); 4] = [
        (&["cnft-asta", "proposed"], Rgb::PROPOSED),
        (&["nftsm", "controller 3"], Rgb::NFTSM),
        (&["nsm", "controller 2"], Rgb::NSM),
        (&["smc", "controller 1"], Rgb::SMC),
    ];
    for (names, color) in known {
        for name in names {
            if lower == *name {
                return color;
            }
            let prefixed = lower
                .strip_prefix(name)
                .is_some_and(|rest| rest.starts_with([' ', '-', '_', '(']));
            if prefixed {
                return color;
            }
        }
    }
    Rgb::OTHERS
        .get(index % Rgb::OTHERS.len())
        .copied()
        .unwrap_or(Rgb::BLACK)
}
