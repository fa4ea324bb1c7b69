//! Definitions 9-14 of the paper, as docs/semantics.md section 3 fixes them, checked together for a
//! composite (its `Mob`, the robot's `Mob` and projection, and optionally the target's).
//!
//! | Def. | name | what is checked |
//! |---|---|---|
//! | 9 | control | sections `s` of `P_robot` (`P_robot ∘ s = Id`): exists, how many, one of them |
//! | 10 | hard | `Mob(composite) ≅ Mob(robot)`; also whether `P_robot` itself is an isomorphism |
//! | 11 | soft | `Mob(composite) ≃ Mob(robot)`; also whether `P_robot` itself is an equivalence |
//! | 12 | critical state | `Mob` from `c` ≅ the target's `Mob` from `P_target(c)` |
//! | 13 | effective | every state has an arrow to a critical state |
//! | 14 | effectively soft | soft (11) and some critical state; effective (13) beside it |
//!
//! Every positive answer is re-checked by the core before it is reported; a failed re-check
//! is [`MobError::WitnessRejected`]. Definitions 12-14 need a target part; without one they are
//! reported as not applicable.
//!
//! The verdicts are typed values ([`Verdict`], [`Facts`]); their `serde::Serialize` form is the
//! JSON of `catcheck robot --json` (the caller serializes them).

use super::block::short_decimal;
use super::critical::{critical_states_with, not_reaching, ComponentVerdict};
use super::section::{check_section, sections};
use super::thin_iso::{
    thin_equivalence, thin_functor_is_equivalence_until, thin_isomorphism, Budget, CandidateError,
    Decision,
};
use crate::check::plural;
use crate::core::ids::ObjId;
use crate::core::thin::Preorder;
use crate::core::thin_functor::{check_monotone, check_thin_isomorphism, MonotoneMap};
use crate::mob::MobError;
use num_bigint::BigUint;
use serde::Serialize;

/// The verdict on one definition.
#[derive(Debug, Clone, Serialize)]
pub struct Verdict {
    /// The definition's number (9-14).
    pub def: u8,
    /// Its name.
    pub name: &'static str,
    /// Holds, does not hold, or undecided / not applicable (`None`).
    pub holds: Option<bool>,
    /// The one-line explanation: witness or counterexample.
    pub detail: String,
    /// The facts behind it (JSON fields beside the others).
    #[serde(flatten)]
    pub facts: Facts,
}

/// An object map as pairs `[x, F x]` (at most 1000).
pub type MapPairs = Vec<(String, String)>;

/// A pair of functors `F: A → B`, `G: B → A` (the first 1000 objects of each).
#[derive(Debug, Clone, PartialEq, Eq, Serialize)]
pub struct Witness {
    /// `F`.
    pub forward: MapPairs,
    /// `G`.
    pub backward: MapPairs,
}

/// The facts behind a verdict, one shape per definition.
#[derive(Debug, Clone, PartialEq, Eq, Serialize)]
#[serde(untagged)]
#[non_exhaustive]
pub enum Facts {
    /// Definition 9.
    Control {
        /// The number of sections found (a decimal string).
        sections: String,
        /// Whether the search was exhaustive.
        complete: bool,
        /// One section, as pairs `[robot state, composite state]`.
        #[serde(skip_serializing_if = "Option::is_none")]
        example: Option<MapPairs>,
    },
    /// Definition 10.
    Hard {
        /// Whether `P_robot` itself is an isomorphism.
        projection_is_isomorphism: bool,
        /// The isomorphism and its inverse, when found.
        #[serde(skip_serializing_if = "Option::is_none")]
        witness: Option<Witness>,
    },
    /// Definition 11.
    Soft {
        /// Whether `P_robot` itself is an equivalence.
        projection_is_equivalence: bool,
        /// The equivalence and a quasi-inverse, when found.
        #[serde(skip_serializing_if = "Option::is_none")]
        witness: Option<Witness>,
    },
    /// Definitions 12-14 without a target part (`applicable` is `false`).
    NotApplicable {
        /// Always `false`.
        applicable: bool,
    },
    /// Definition 12.
    Critical {
        /// The critical states.
        critical: usize,
        /// The states left undecided.
        undecided: usize,
        /// The critical states through `P_target` itself.
        through_projection: usize,
        /// The first 1000 critical states.
        examples: Vec<String>,
    },
    /// Definition 13.
    Effective {
        /// The states with no arrow to a critical state.
        not_reaching: usize,
        /// The first 1000 of them.
        examples: Vec<String>,
    },
    /// Definition 14.
    EffectivelySoft {
        /// Definition 13's answer, beside it.
        effective: Option<bool>,
    },
}

/// The report of `catcheck robot`.
#[derive(Debug, Clone)]
pub struct RobotReport {
    /// One verdict per definition, 9 to 14.
    pub verdicts: Vec<Verdict>,
    /// Whether a target part was given (Definitions 12-14 apply).
    pub has_target: bool,
}

impl RobotReport {
    /// The verdict on definition `def`.
    pub fn get(&self, def: u8) -> Option<&Verdict> {
        self.verdicts.iter().find(|v| v.def == def)
    }
}

/// Options of the checks.
#[derive(Debug, Clone)]
pub struct Options {
    /// Search nodes for the sections of Definition 9.
    pub max_section_nodes: u64,
    /// Budget of each isomorphism or equivalence search.
    pub budget: Budget,
    /// How many examples to name in a line.
    pub examples: usize,
    /// Definition 12 read as "`P_target` restricts to an isomorphism" instead of "isomorphic".
    pub critical_through_projection: bool,
}

impl Default for Options {
    fn default() -> Self {
        Options {
            max_section_nodes: 1_000_000,
            budget: Budget::unlimited().with_max_nodes(Some(10_000_000)),
            examples: 3,
            critical_through_projection: false,
        }
    }
}

fn names(p: &Preorder, xs: &[ObjId], n: usize) -> String {
    let mut s: Vec<String> = xs
        .iter()
        .take(n)
        .map(|&x| p.object_name(x).into_owned())
        .collect();
    if xs.len() > n {
        s.push(format!("... ({} more)", xs.len() - n));
    }
    s.join(", ")
}

/// `a ↦ b, c ↦ d, ... (k more)` for the first `n` objects.
fn map_text(src: &Preorder, dst: &Preorder, f: &MonotoneMap, n: usize) -> String {
    let mut v: Vec<String> = src
        .objects()
        .take(n)
        .map(|x| {
            format!(
                "{} ↦ {}",
                src.object_name(x),
                dst.object_name(f.objects[x.index()])
            )
        })
        .collect();
    if src.n_objects() > n {
        v.push(format!(
            "... ({} more; --json gives up to 1000)",
            src.n_objects() - n
        ));
    }
    v.join(", ")
}

/// The object map as `[[x, F x], ...]` (at most 1000 pairs).
fn map_pairs(src: &Preorder, dst: &Preorder, f: &MonotoneMap) -> MapPairs {
    src.objects()
        .take(1000)
        .map(|x| {
            (
                src.object_name(x).into_owned(),
                dst.object_name(f.objects[x.index()]).into_owned(),
            )
        })
        .collect()
}

/// `F` and `G` as a [`Witness`].
fn witness(a: &Preorder, b: &Preorder, f: &MonotoneMap, g: &MonotoneMap) -> Option<Witness> {
    Some(Witness {
        forward: map_pairs(a, b, f),
        backward: map_pairs(b, a, g),
    })
}

/// The names of the first 1000 of `xs`.
fn first_names(p: &Preorder, xs: &[ObjId]) -> Vec<String> {
    xs.iter()
        .take(1000)
        .map(|&x| p.object_name(x).into_owned())
        .collect()
}

fn big(x: &BigUint) -> String {
    let s = short_decimal(x);
    if s.contains('…') {
        format!("{s}, exact in --json,")
    } else {
        s
    }
}

fn verdict(
    def: u8,
    name: &'static str,
    holds: Option<bool>,
    detail: String,
    facts: Facts,
) -> Verdict {
    Verdict {
        def,
        name,
        holds,
        detail,
        facts,
    }
}

/// Definitions 10 and 11: the same shape of verdict, on an isomorphism or an equivalence.
#[derive(Clone, Copy)]
enum Pair {
    Hard,
    Soft,
}

impl Pair {
    /// The verdict; `projection`: whether `P_robot` itself is the witness.
    fn verdict(
        self,
        holds: Option<bool>,
        detail: String,
        projection: bool,
        witness: Option<Witness>,
    ) -> Verdict {
        match self {
            Pair::Hard => verdict(
                10,
                "hard",
                holds,
                detail,
                Facts::Hard {
                    projection_is_isomorphism: projection,
                    witness,
                },
            ),
            Pair::Soft => verdict(
                11,
                "soft",
                holds,
                detail,
                Facts::Soft {
                    projection_is_equivalence: projection,
                    witness,
                },
            ),
        }
    }
}

/// Whether `p` is an isomorphism `c → r`: `Ok(inverse)` re-checked by the core, or why not
/// (in words, for the verdict's line).
fn projection_is_isomorphism(
    c: &Preorder,
    r: &Preorder,
    p: &MonotoneMap,
) -> Result<MonotoneMap, String> {
    let mut inv: Vec<Option<ObjId>> = vec![None; r.n_objects()];
    for x in c.objects() {
        let y = p.objects[x.index()];
        if let Some(x0) = inv[y.index()] {
            return Err(format!(
                "not injective: composite states {} and {} both go to {}",
                c.object_name(x0),
                c.object_name(x),
                r.object_name(y)
            ));
        }
        inv[y.index()] = Some(x);
    }
    let g: Vec<ObjId> = r
        .objects()
        .map(|y| {
            inv[y.index()].ok_or_else(|| {
                format!(
                    "not surjective: no composite state goes to {}",
                    r.object_name(y)
                )
            })
        })
        .collect::<Result<_, _>>()?;
    let g = MonotoneMap { objects: g };
    match check_thin_isomorphism(c, r, p, &g) {
        Ok(()) => Ok(g),
        Err(e) => Err(format!(
            "bijective on objects but its inverse is not a functor: {}",
            e.describe(r, c, &g)
        )),
    }
}

/// Checks Definitions 9-14. `pr` and `target.1` must be functors (checked here first; a
/// failure is [`MobError::NotAFunctor`]).
pub fn robot_report(
    c: &Preorder,
    r: &Preorder,
    pr: &MonotoneMap,
    target: Option<(&Preorder, &MonotoneMap)>,
    opts: &Options,
) -> Result<RobotReport, MobError> {
    check_functors(c, r, pr, target)?;
    let mut out = Vec::new();
    out.push(control_verdict(c, r, pr, target, opts)?);
    let (v10, p_iso) = hard_verdict(c, r, pr, opts)?;
    out.push(v10);
    let v11 = soft_verdict(c, r, pr, &p_iso, opts)?;
    let soft = v11.holds;
    out.push(v11);
    let Some((t, pt)) = target else {
        out.extend(not_applicable_verdicts());
        return Ok(RobotReport {
            verdicts: out,
            has_target: false,
        });
    };
    out.extend(critical_verdicts(c, t, pt, soft, opts)?);
    Ok(RobotReport {
        verdicts: out,
        has_target: true,
    })
}

/// The first step of [`robot_report`]: `pr` (and the target's projection, when there is one)
/// must be functors; the first broken arrow is [`MobError::NotAFunctor`].
fn check_functors(
    c: &Preorder,
    r: &Preorder,
    pr: &MonotoneMap,
    target: Option<(&Preorder, &MonotoneMap)>,
) -> Result<(), MobError> {
    if let Some(v) = check_monotone(c, r, pr, 1).first() {
        return Err(MobError::NotAFunctor {
            part: "robot",
            why: v.describe(c, r, pr),
        });
    }
    if let Some((t, pt)) = target {
        if let Some(v) = check_monotone(c, t, pt, 1).first() {
            return Err(MobError::NotAFunctor {
                part: "target",
                why: v.describe(c, t, pt),
            });
        }
    }
    Ok(())
}

/// Definition 9 (control): the sections of `P_robot`, counted by [`sections`]; the one shown
/// is re-checked by the core (a failure is [`MobError::WitnessRejected`]).
fn control_verdict(
    c: &Preorder,
    r: &Preorder,
    pr: &MonotoneMap,
    target: Option<(&Preorder, &MonotoneMap)>,
    opts: &Options,
) -> Result<Verdict, MobError> {
    let ex = opts.examples;
    let s = sections(c, r, pr, opts.max_section_nodes);
    let v9 = if let Some(rho) = s.empty_fibre {
        verdict(
            9,
            "control",
            Some(false),
            format!(
                "does not hold: robot state {} is the projection of no composite state, so \
                P_robot has no section",
                r.object_name(rho)
            ),
            Facts::Control {
                sections: "0".into(),
                complete: true,
                example: None,
            },
        )
    } else if let Some(sec) = &s.example {
        check_section(c, r, pr, sec)
            .map_err(|e| MobError::rejected("the section found", e.to_string()))?;
        let robots: Vec<ObjId> = r.objects().collect();
        let shown: Vec<String> = robots
            .iter()
            .take(ex)
            .map(|&rho| {
                let x = sec.objects[rho.index()];
                match target {
                    Some((t, pt)) => format!(
                        "{} ↦ {} (target {})",
                        r.object_name(rho),
                        c.object_name(x),
                        t.object_name(pt.objects[x.index()])
                    ),
                    None => format!("{} ↦ {}", r.object_name(rho), c.object_name(x)),
                }
            })
            .collect();
        let more = if robots.len() > ex {
            format!(", ... ({} more)", robots.len() - ex)
        } else {
            String::new()
        };
        let count = if s.complete {
            big(&s.count)
        } else {
            format!(
                "at least {} (search stopped after {} nodes)",
                big(&s.count),
                s.nodes
            )
        };
        let plural = if s.complete && s.count == BigUint::from(1u32) {
            "section"
        } else {
            "sections"
        };
        let drives = if target.is_some() {
            "; the robot controls the target through s: robot state η puts the target at \
            P_target(s(η))"
        } else {
            ""
        };
        verdict(
            9,
            "control",
            Some(true),
            format!(
                "holds: {count} {plural} s of P_robot (P_robot∘s = Id, re-checked by the core); \
                one: {}{more}{drives}",
                shown.join(", ")
            ),
            Facts::Control {
                sections: s.count.to_string(),
                complete: s.complete,
                example: Some(map_pairs(r, c, sec)),
            },
        )
    } else if s.complete {
        verdict(
            9,
            "control",
            Some(false),
            "does not hold: exhaustive search, no functor s with P_robot∘s = Id (every choice of \
            fibres breaks an arrow of Mob(robot))"
                .into(),
            Facts::Control {
                sections: "0".into(),
                complete: true,
                example: None,
            },
        )
    } else {
        verdict(
            9,
            "control",
            None,
            format!(
                "undecided: no section found within {} search nodes",
                s.nodes
            ),
            Facts::Control {
                sections: "0".into(),
                complete: false,
                example: None,
            },
        )
    };
    Ok(v9)
}

/// Definition 10 (hard). The projection is tried first: when it is an isomorphism it is the
/// witness; otherwise [`thin_isomorphism`] searches on `opts.budget`. Returns the verdict and
/// the projection's inverse (or why it is not an isomorphism), which Definition 11 reuses.
fn hard_verdict(
    c: &Preorder,
    r: &Preorder,
    pr: &MonotoneMap,
    opts: &Options,
) -> Result<(Verdict, Result<MonotoneMap, String>), MobError> {
    let ex = opts.examples;
    let p_iso = projection_is_isomorphism(c, r, pr);
    let v10 = match &p_iso {
        Ok(g) => {
            let detail = format!(
                "holds: P_robot is an isomorphism Mob(composite) ≅ Mob(robot) ({} each; inverse \
                re-checked by the core): {}",
                plural(c.n_objects(), "object"),
                map_text(c, r, pr, ex)
            );
            Pair::Hard.verdict(Some(true), detail, true, witness(c, r, pr, g))
        }
        Err(pwhy) => match thin_isomorphism(c, r, &opts.budget)? {
            Decision::Yes((f, g)) => {
                check_thin_isomorphism(c, r, &f, &g).map_err(|e| {
                    MobError::rejected("the isomorphism found", e.describe(c, r, &f))
                })?;
                let detail = format!(
                    "holds: Mob(composite) ≅ Mob(robot) ({} each; isomorphism re-checked by the \
                    core): {}; though P_robot itself is not one ({pwhy})",
                    plural(c.n_objects(), "object"),
                    map_text(c, r, &f, ex)
                );
                Pair::Hard.verdict(Some(true), detail, false, witness(c, r, &f, &g))
            }
            Decision::No(why) => {
                let detail = format!(
                    "does not hold: Mob(composite) ≇ Mob(robot): {why}; P_robot is not an \
                    isomorphism ({pwhy})"
                );
                Pair::Hard.verdict(Some(false), detail, false, None)
            }
            Decision::Undecided(why) => {
                let detail = format!("undecided: {why}; P_robot is not an isomorphism ({pwhy})");
                Pair::Hard.verdict(None, detail, false, None)
            }
        },
    };
    Ok((v10, p_iso))
}

/// Definition 11 (soft). Likewise: when the projection is an isomorphism (`p_iso`, from
/// Definition 10) or an equivalence it is the witness; otherwise [`thin_equivalence`] searches
/// on `opts.budget`.
fn soft_verdict(
    c: &Preorder,
    r: &Preorder,
    pr: &MonotoneMap,
    p_iso: &Result<MonotoneMap, String>,
    opts: &Options,
) -> Result<Verdict, MobError> {
    let ex = opts.examples;
    let p_eq = match p_iso {
        Ok(g) => Ok(g.clone()),
        // On the searches' clock (the test is linear, but a big scene takes seconds).
        Err(_) => thin_functor_is_equivalence_until(c, r, pr, &|| opts.budget.expired()),
    };
    let v11 = match &p_eq {
        Err(CandidateError::Stopped(why)) => Pair::Soft.verdict(
            None,
            format!("undecided: stopped {why} (whether P_robot is an equivalence)"),
            false,
            None,
        ),
        Ok(g) => {
            crate::core::check_thin_equivalence(c, r, pr, g)
                .map_err(|e| MobError::rejected("the quasi-inverse found", e.describe(c, r, pr)))?;
            let detail = format!(
                "holds: P_robot is an equivalence Mob(composite) ≃ Mob(robot) (full, faithful, \
                essentially surjective; skeletons of {}; quasi-inverse G re-checked by the core, \
                η and ε are reachability facts): G: {}",
                plural(c.n_components(), "object"),
                map_text(r, c, g, ex)
            );
            Pair::Soft.verdict(Some(true), detail, true, witness(c, r, pr, g))
        }
        Err(pwhy) => match thin_equivalence(c, r, &opts.budget)? {
            Decision::Yes((f, g)) => {
                crate::core::check_thin_equivalence(c, r, &f, &g).map_err(|e| {
                    MobError::rejected("the equivalence found", e.describe(c, r, &f))
                })?;
                let detail = format!(
                    "holds: Mob(composite) ≃ Mob(robot) (isomorphic skeletons of {}; F, G \
                    re-checked by the core): F: {}; G: {}; though P_robot itself is not an \
                    equivalence ({pwhy})",
                    plural(c.n_components(), "object"),
                    map_text(c, r, &f, ex),
                    map_text(r, c, &g, ex)
                );
                Pair::Soft.verdict(Some(true), detail, false, witness(c, r, &f, &g))
            }
            Decision::No(why) => {
                let detail = format!(
                    "does not hold: Mob(composite) ≄ Mob(robot): {why}; P_robot is not an \
                    equivalence ({pwhy})"
                );
                Pair::Soft.verdict(Some(false), detail, false, None)
            }
            Decision::Undecided(why) => {
                let detail = format!("undecided: {why}; P_robot is not an equivalence ({pwhy})");
                Pair::Soft.verdict(None, detail, false, None)
            }
        },
    };
    Ok(v11)
}

/// Definitions 12-14 without a target part: three verdicts "not applicable".
fn not_applicable_verdicts() -> Vec<Verdict> {
    [
        (12u8, "critical state"),
        (13, "effective"),
        (14, "effectively soft"),
    ]
    .into_iter()
    .map(|(d, n)| {
        verdict(
            d,
            n,
            None,
            "not applicable: needs a composite with a target part".into(),
            Facts::NotApplicable { applicable: false },
        )
    })
    .collect()
}

/// Definitions 12-14 with the target `(t, pt)`: the critical states (12, searched by
/// [`critical_states_with`] on `opts.budget`), whether every state reaches one (13), and,
/// with `soft` (the verdict of Definition 11), effective softness (14).
fn critical_verdicts(
    c: &Preorder,
    t: &Preorder,
    pt: &MonotoneMap,
    soft: Option<bool>,
    opts: &Options,
) -> Result<[Verdict; 3], MobError> {
    let ex = opts.examples;
    let cs = critical_states_with(c, t, pt, &opts.budget, opts.critical_through_projection)?;
    let n_crit = cs.critical.len();
    let via: usize = cs
        .critical
        .iter()
        .filter(|x| {
            matches!(
                cs.components[c.component(**x)],
                ComponentVerdict::Critical {
                    via_projection: true
                }
            )
        })
        .count();
    let first_not = cs.components.iter().find_map(|v| match v {
        ComponentVerdict::NotCritical(why) => Some(why.clone()),
        _ => None,
    });
    let und = cs.undecided.len();
    let mut detail12 = format!(
        "{n_crit} of {} {} critical{}",
        plural(c.n_objects(), "state"),
        if n_crit == 1 { "is" } else { "are" },
        if n_crit > 0 {
            format!(
                ": {} ({via} of them through P_target itself; isomorphisms re-checked by the core)",
                names(c, &cs.critical, ex)
            )
        } else {
            String::new()
        }
    );
    if und > 0 {
        detail12.push_str(&format!("; {und} undecided (search budget)"));
    }
    if let Some(w) = &first_not {
        detail12.push_str(&format!("; not critical, e.g.: {w}"));
    }
    let v12 = verdict(
        12,
        "critical state",
        if n_crit > 0 {
            Some(true)
        } else if und > 0 {
            None
        } else {
            Some(false)
        },
        detail12,
        Facts::Critical {
            critical: n_crit,
            undecided: und,
            through_projection: via,
            examples: first_names(c, &cs.critical),
        },
    );
    let (fail, unknown) = not_reaching(c, &cs);
    let effective = if !fail.is_empty() {
        Some(false)
    } else if !unknown.is_empty() {
        None
    } else {
        Some(true)
    };
    let detail13 = match effective {
        Some(true) => "holds: every state has an arrow to a critical state".to_string(),
        Some(false) => format!(
            "does not hold: {} of {} states have no arrow to any critical state, e.g. {}",
            fail.len(),
            c.n_objects(),
            names(c, &fail, ex)
        ),
        None => format!(
            "undecided: {} states reach only components left undecided",
            unknown.len()
        ),
    };
    let v13 = verdict(
        13,
        "effective",
        effective,
        detail13,
        Facts::Effective {
            not_reaching: fail.len(),
            examples: first_names(c, &fail),
        },
    );
    let has_crit = if n_crit > 0 {
        Some(true)
    } else if und > 0 {
        None
    } else {
        Some(false)
    };
    let v14 = effectively_soft_verdict(soft, has_crit, effective, n_crit);
    Ok([v12, v13, v14])
}

/// Definition 14 from the verdicts it combines: `soft` (11), `has_crit` (12), `effective` (13,
/// shown beside it) and the number of critical states.
fn effectively_soft_verdict(
    soft: Option<bool>,
    has_crit: Option<bool>,
    effective: Option<bool>,
    n_crit: usize,
) -> Verdict {
    let es = match (soft, has_crit) {
        (Some(true), Some(true)) => Some(true),
        (Some(false), _) | (_, Some(false)) => Some(false),
        _ => None,
    };
    let eff_word = match effective {
        Some(true) => "effective: yes",
        Some(false) => "effective: no",
        None => "effective: undecided",
    };
    let detail14 = match es {
        Some(true) => format!(
            "holds: soft, with {} ({eff_word})",
            plural(n_crit, "critical state")
        ),
        Some(false) => format!(
            "does not hold: {} ({eff_word})",
            match (soft, has_crit) {
                (Some(false), Some(false)) => "not soft and no critical state".to_string(),
                (Some(false), _) => "not soft".to_string(),
                _ => "no critical state".to_string(),
            }
        ),
        None => format!("undecided ({eff_word})"),
    };
    verdict(
        14,
        "effectively soft",
        es,
        detail14,
        Facts::EffectivelySoft { effective },
    )
}
