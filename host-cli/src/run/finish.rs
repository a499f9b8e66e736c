//! The end of a finished `swirl run`: `summary.json`, then the closing
//! report (text or `--json`) with every file written, the ledger's and
//! the fields' too.

use super::Job;
use super::dir::io_failure;
use crate::args::RunArgs;
use crate::exit::{CliError, print};
use crate::report::{Record, closing_report, json_report, longer_command, summary};
use swirl_host::run::output::{self, read_timeseries};
use swirl_host::run::{Simulation, atomic};

/// Writes `summary.json` of a finished run (`record.wall_s`: seconds of
/// stepping, resumed parts included) and prints the closing report, which
/// lists the ledger's files (where the run keeps one) and the `fields`
/// files too.
pub(super) fn finish(
    args: &RunArgs,
    job: &Job,
    sim: &dyn Simulation,
    record: Record,
    fields: &[String],
) -> Result<(), CliError> {
    let s = &job.scenario;
    let sums = read_timeseries(&job.dir.join(output::TIMESERIES), s.average_from())
        .map_err(CliError::failure)?;
    let summary = summary(s, &job.origin, sim, &sums, record)?;
    let json = serde_json::to_string_pretty(&summary)
        .map_err(|e| CliError::failure(format!("cannot encode the summary: {e}")))?;
    let path = job.dir.join(output::SUMMARY);
    atomic::write(&path, format!("{json}\n").as_bytes()).map_err(|e| {
        io_failure(
            &job.dir,
            format!("cannot write {}: {e}", path.display()),
            true,
        )
    })?;
    let longer = longer_command(&job.dir, 10.0 * s.run.periods);
    let dumped = job.dir.join(swirl_host::run::dump::TRAJECTORY).is_file();
    let ledger = swirl_host::run::ledger::LEDGER;
    let mut extra: Vec<String> = Vec::new();
    if job.dir.join(ledger).is_file() {
        extra.extend([ledger.to_owned(), swirl_host::units::sidecar_name(ledger)]);
    }
    extra.extend(fields.iter().cloned());
    let fields = &extra[..];
    if args.json {
        print(&json_report(&summary, &job.dir, dumped, fields, &longer)?)
    } else if args.quiet {
        Ok(())
    } else {
        print(&closing_report(
            &summary, s, &job.dir, dumped, fields, &longer,
        ))
    }
}
