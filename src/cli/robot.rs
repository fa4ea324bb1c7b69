//! `catcheck robot`: Definitions 9-14 for a composite of a theory file (the work is in
//! `catcheck::mob::scene`).

use super::args::{CriticalArg, RobotArgs};
use super::load::{finish, read_fail, Stop};
use super::{CliError, EXIT_FAILS, EXIT_HOLDS, EXIT_UNDECIDED};
use catcheck::mob::definitions::Options;
use catcheck::mob::read::load_file_within;
use catcheck::mob::scene::check_robot;
use catcheck::theory::spec::split_entry;
use std::path::Path;

/// Runs `catcheck robot`.
pub fn run(a: RobotArgs) -> Result<i32, CliError> {
    let run = robot_run(&a);
    finish("robot", a.json, a.time.timeout, run)
}

fn robot_run(a: &RobotArgs) -> Result<i32, Stop> {
    let (file, name) = split_entry(&a.file);
    // The clock starts before the file is read: the reading looks at it too.
    let read_budget = super::watch::observed(a.time.budget()?.with_max_states(Some(a.max_states)));
    // A progress line while the file is read; Definitions 9-14 have their own spinner.
    let watch = super::watch::Watch::start("catcheck robot", a.json);
    let loaded = load_file_within(Path::new(file), &read_budget);
    watch.finish();
    let shown = catcheck::theory::input_name(Path::new(file));
    let theory = loaded.map_err(|e| read_fail(e, &shown))?;
    let opts = Options {
        max_section_nodes: a.max_section_nodes,
        budget: read_budget.clone().with_max_nodes(Some(a.max_nodes)),
        examples: a.examples,
        critical_through_projection: a.critical == CriticalArg::ThroughProjection,
    };
    let bar = catcheck::progress::Bar::spinner("catcheck robot", "Definitions 9-14", a.json);
    let ans = check_robot(&theory, file, name, &opts);
    drop(bar);
    let ans = ans?;
    if a.json {
        // Through a `Value`: its keys come out sorted, as they always have.
        super::print_json("robot", &ans)?;
    } else {
        outln!("{}", ans.summary)?;
        for v in &ans.definitions {
            outln!("Def. {:<2} {}: {}", v.def, v.name, v.detail)?;
        }
        // Beside Definition 9: the best sections, if P_robot has adjoints.
        for (word, a) in [("left", &ans.adjoints.left), ("right", &ans.adjoints.right)] {
            outln!("Adj. {word:<5} {}", a.detail)?;
        }
    }
    Ok(match ans.holds {
        Some(true) => EXIT_HOLDS,
        Some(false) => EXIT_FAILS,
        None => EXIT_UNDECIDED,
    })
}
