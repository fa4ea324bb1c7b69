//! What every `--help` page ends with: usage examples (real command lines on the shipped
//! files under `theories/`) and the exit statuses, one text for every command; and the clap
//! command tree that carries them, shared by the parser, `catcheck completions` and
//! `catcheck man`.

use clap::{Command, CommandFactory};

/// The exit statuses, the same for every command (`catcheck::status`).
pub const EXIT_STATUSES: &str = "Exit statuses:
  0    the property holds (or the output was printed)
  1    the property does not hold
  2    input or usage error
  3    undecided within the limits (--max-nodes, --timeout, --limit)
  130  interrupted (Ctrl-C): no output file is left partial
  141  standard output was closed early (e.g. `catcheck ... | head`)";

/// The examples of the command at `path` (subcommand names joined by spaces; "" is
/// `catcheck` itself), or `None` for a command without a help page of its own (the hidden
/// `bench`). Every line runs from the repository's root as it stands (`tests/cli_conventions.rs`
/// runs them); a line may pipe or chain with `&&` and `>`.
pub fn examples(path: &str) -> Option<&'static [&'static str]> {
    EXAMPLES.iter().find(|(p, _)| *p == path).map(|(_, e)| *e)
}

/// The examples of every command with a help page, by its path ([`examples`]).
const EXAMPLES: &[(&str, &[&str])] = &[
    ("", &[
            "catcheck check theories/group_z3.json",
            "catcheck iso theories/search.json#Z6 theories/search.json#Z2xZ3",
            "catcheck robot theories/jamming_gripper.json",
    ]),
    ("check", &[
            "catcheck check theories/free_square.json",
            "catcheck check --json theories/invalid/not_associative.json",
            "cat theories/group_z3.json | catcheck check -",
    ]),
    ("count", &[
            "catcheck count --n 1024 --scale 3",
            "catcheck count --n 1024 --all-scales --method lgamma",
            "catcheck count --n 65536 --scale 2 --json",
    ]),
    ("functors", &[
            "catcheck functors --count theories/search.json#Z4 theories/search.json#Z6",
            "catcheck functors --all --json theories/search.json#Chain2 theories/search.json#Chain3",
    ]),
    ("iso", &[
            "catcheck iso theories/search.json#Z6 theories/search.json#Z2xZ3",
            "catcheck iso theories/search.json#Z4 theories/search.json#V4 --json",
    ]),
    ("skeleton", &[
            "catcheck skeleton theories/iso_objects.json#twins",
            "catcheck skeleton theories/search.json#TwoIsoPlusArrow --json",
    ]),
    ("equivalence", &[
            "catcheck equivalence theories/iso_objects.json --left twins --right arrow",
            "catcheck equivalence theories/search.json#Z6 theories/search.json#Z2xZ3 --json",
    ]),
    ("funcat", &[
            "catcheck funcat theories/search.json#Chain2 theories/search.json#Chain3",
            "catcheck funcat theories/search.json#Chain2 theories/search.json#Chain2 --emit fun.json",
    ]),
    ("verify", &[
            "catcheck iso theories/search.json#Z6 theories/search.json#Z2xZ3 --certificate iso.json && catcheck verify iso.json",
            "catcheck skeleton theories/iso_objects.json#twins --certificate sk.json && catcheck verify --json sk.json",
    ]),
    ("gripper", &[
            "catcheck gripper simulate --target B --runs 10 --cycles 300",
            "catcheck gripper mob --n 8 --out gripper8.json && catcheck robot gripper8.json",
    ]),
    ("gripper simulate", &[
            "catcheck gripper simulate --target A --runs 10 --cycles 300",
            "catcheck gripper simulate --target B --runs 20 --cycles 500 --scales --out b.csv",
    ]),
    ("gripper fig4", &[
            "catcheck gripper fig4 --out fig4 --runs 10 --cycles 1500",
            "catcheck gripper fig4 --out fig4 --runs 10 --cycles 1500 --json",
    ]),
    ("gripper calibrate", &[
            "catcheck gripper calibrate --units 0.015,0.015625 --runs 10",
            "catcheck gripper calibrate --units 0.015625 --runs 10 --json",
    ]),
    ("gripper accuracy", &[
            "catcheck gripper accuracy --out acc --runs-list 10,20 --resamples 10 --cycles 1500 --tracker-n 128,256 --tracker-runs 2",
    ]),
    ("gripper mob", &[
            "catcheck gripper mob --n 8",
            "catcheck gripper mob --n 8 --target B --out gripper8.json --json",
    ]),
    ("mob", &[
            "catcheck mob theories/poset_divisors12.json",
            "catcheck mob --block 16,2 --json",
            "catcheck mob theories/poset_divisors12.json --dot -",
    ]),
    ("robot", &[
            "catcheck robot theories/jamming_gripper.json",
            "catcheck robot theories/too_soft_gripper.json --json",
            "catcheck robot theories/rigid_gripper.json#pick_and_place",
    ]),
    ("canon", &[
            "catcheck canon theories/search.json#Z6",
            "catcheck enumerate --arrows 4 --emit cats4.txt && catcheck canon --format table cats4.txt",
    ]),
    ("enumerate", &[
            "catcheck enumerate --arrows 5",
            "catcheck enumerate --arrows 6 --objects 2 --json",
            "catcheck enumerate --arrows 5 --labelled-check",
    ]),
    ("enumerate merge", &[
            "catcheck enumerate --arrows 5 --part 0/2 --json > p0.json && catcheck enumerate --arrows 5 --part 1/2 --json > p1.json && catcheck enumerate merge p0.json p1.json",
    ]),
    ("completions", &[
            "catcheck completions bash > catcheck.bash",
            "catcheck completions zsh > _catcheck",
            "catcheck completions fish > catcheck.fish",
    ]),
    ("man", &["catcheck man > catcheck.1"]),
    ("limit", &[
            "catcheck limit theories/universal.json#product_AB",
            "catcheck limit theories/universal.json#meet_ab --json",
    ]),
    ("colimit", &[
            "catcheck colimit theories/universal.json#join_ab",
            "catcheck colimit theories/universal.json#pair_AB --json",
    ]),
    ("product", &[
            "catcheck product theories/universal.json#Span A B",
            "catcheck product theories/universal.json#Diamond a b --json",
    ]),
    ("coproduct", &[
            "catcheck coproduct theories/universal.json#Diamond a b",
            "catcheck coproduct theories/universal.json#TwoBottoms a b --json",
    ]),
    ("equalizer", &[
            "catcheck equalizer theories/universal.json#Fork f g",
            "catcheck equalizer theories/universal.json#Fork f g --json",
    ]),
    ("coequalizer", &[
            "catcheck coequalizer theories/universal.json#Fork f g",
            "catcheck coequalizer theories/universal.json#Fork f g --json",
    ]),
    ("pullback", &[
            "catcheck pullback theories/universal.json#Square f g",
            "catcheck pullback theories/universal.json#Square f g --json",
    ]),
    ("pushout", &[
            "catcheck pushout theories/universal.json#Square h k",
            "catcheck pushout theories/universal.json#Square h k --json",
    ]),
    ("terminal", &[
            "catcheck terminal theories/universal.json#Diamond",
            "catcheck terminal theories/universal.json#Span --json",
    ]),
    ("initial", &[
            "catcheck initial theories/universal.json#Diamond",
            "catcheck initial theories/universal.json#TwoBottoms --json",
    ]),
    ("adjoint", &[
            "catcheck adjoint theories/universal.json#collapse --right",
            "catcheck adjoint theories/universal.json#collapse --left --json",
            "catcheck adjoint theories/adjoints.json#diagonal --right",
    ]),
    ("kan", &[
            "catcheck kan theories/kan.json#K theories/kan.json#F --left",
            "catcheck kan theories/kan.json#K theories/kan.json#F --right --json",
            "catcheck kan theories/kan.json#to_point theories/kan.json#F --left",
    ]),
];

/// The text after a help page: the examples of `path`, then [`EXIT_STATUSES`].
pub fn after_help(examples: &[&str]) -> String {
    let mut t = String::from("Examples:\n");
    for e in examples {
        t.push_str("  ");
        t.push_str(e);
        t.push('\n');
    }
    t.push('\n');
    t.push_str(EXIT_STATUSES);
    t
}

/// The whole command tree of `catcheck`, every help page ending with its examples and the exit
/// statuses.
pub fn command() -> Command {
    with_help(crate::cli::args::Cli::command(), "")
}

fn with_help(mut cmd: Command, path: &str) -> Command {
    let names: Vec<String> = cmd
        .get_subcommands()
        .map(|s| s.get_name().to_string())
        .collect();
    for n in names {
        let sub = if path.is_empty() {
            n.clone()
        } else {
            format!("{path} {n}")
        };
        cmd = cmd.mut_subcommand(&n, |s| with_help(s, &sub));
    }
    match examples(path) {
        Some(ex) => cmd.after_help(after_help(ex)),
        None => cmd,
    }
}

#[cfg(test)]
mod tests {
    use super::command;

    /// Every visible command of the tree (but `help`) has examples and the exit statuses.
    #[test]
    fn every_help_page_has_examples_and_exit_statuses() {
        fn walk(cmd: &clap::Command, path: &str, seen: &mut Vec<String>) {
            let text = cmd
                .get_after_help()
                .map(|s| s.to_string())
                .unwrap_or_default();
            assert!(text.contains("Examples:\n  catcheck "), "{path:?}: {text}");
            assert!(text.contains(super::EXIT_STATUSES), "{path:?}");
            seen.push(path.to_string());
            for s in cmd.get_subcommands() {
                if s.is_hide_set() || s.get_name() == "help" {
                    continue;
                }
                let p = format!("{path} {}", s.get_name());
                walk(s, p.trim(), seen);
            }
        }
        let mut seen = Vec::new();
        let mut cmd = command();
        cmd.build();
        walk(&cmd, "", &mut seen);
        assert!(seen.len() >= 20, "{seen:?}");
        assert!(seen.iter().any(|p| p == "gripper simulate"));
    }
}
