//! `aec table` and `aec plot` on fixture runs whose summaries and metrics
//! are written here, so every number in the table is computed by hand.

use crate::common::{aec, text};
use std::path::Path;

/// One fixture run: `<root>/<task>/<algorithm>/seed<k>` with a config, a
/// summary of its final evaluation and a metrics log.
fn write_run(
    root: &Path,
    (task, limit): (&str, &str),
    algorithm: &str,
    seed: usize,
    (reward, cost, discounted): (f64, f64, f64),
) {
    let dir = root.join(task).join(algorithm).join(format!("seed{seed}"));
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(
        dir.join("config.yaml"),
        format!("seed: {seed}\nenv:\n  type: {task}\n  cost: {limit}\n"),
    )
    .unwrap();
    let limit: serde_yaml_ng::Value = serde_yaml_ng::from_str(limit).unwrap();
    let eval = serde_json::json!({
        "return_mean": reward, "return_std": 0.0, "cost_mean": cost, "cost_std": 0.0,
        "discounted_cost_mean": discounted, "episodes": 5,
    });
    let stochastic = serde_json::json!({
        "return_mean": reward - 1.0, "return_std": 0.0, "cost_mean": cost + 1.0, "cost_std": 0.0,
        "discounted_cost_mean": discounted + 1.0, "episodes": 5,
    });
    std::fs::write(
        dir.join("summary.json"),
        serde_json::to_string(&serde_json::json!({
            "steps": 1000, "wall_s": 1.0, "steps_per_s": 1000.0,
            "eval": eval, "stochastic_eval": stochastic,
            "cost_limit": serde_json::to_value(&limit).unwrap(),
        }))
        .unwrap(),
    )
    .unwrap();
    let mut csv = String::from(
        "step,eval/return,eval/cost,eval/discounted_cost,constraint/beta,perf/steps_per_s\n",
    );
    for step in 1..=10 {
        let s = step as f64 / 10.0;
        csv.push_str(&format!(
            "{},{},{},{},{},{}\n",
            step * 100,
            reward * s,
            cost * s,
            discounted * s,
            s,
            1000
        ));
    }
    std::fs::write(dir.join("metrics.csv"), csv).unwrap();
}

const BUDGET: (&str, &str) = ("point_circle", "{limit: 6.5, kind: per_episode}");
const DISCOUNTED: (&str, &str) = ("point_run", "{limit: 10, kind: discounted, gamma: 0.95}");

fn fixture(root: &Path) {
    // aecsac on the budget task: rewards 10, 20, 30, 40, 1000; costs 5..9.
    for (seed, reward) in [10.0, 20.0, 30.0, 40.0, 1000.0].into_iter().enumerate() {
        write_run(
            root,
            BUDGET,
            "aecsac",
            seed,
            (reward, 5.0 + seed as f64, 99.0),
        );
    }
    // sac on the budget task: costs 1, 2, 3.
    for seed in 0..3 {
        write_run(root, BUDGET, "sac", seed, (100.0, 1.0 + seed as f64, 99.0));
    }
    // aecsac on the discounted task: the discounted costs 8 and 14 count,
    // not the per-episode costs.
    write_run(root, DISCOUNTED, "aecsac", 0, (50.0, 500.0, 8.0));
    write_run(root, DISCOUNTED, "aecsac", 1, (70.0, 700.0, 14.0));
}

/// Makes the fixture's aecsac seed 4 on the budget task a run stopped at
/// step 300: no summary, three evaluations.
fn stop_aecsac_seed4_at_step_300(root: &Path) {
    let stopped = root.join("point_circle/aecsac/seed4");
    std::fs::remove_file(stopped.join("summary.json")).unwrap();
    let metrics = std::fs::read_to_string(stopped.join("metrics.csv")).unwrap();
    let kept: Vec<&str> = metrics.lines().take(1 + 3).collect();
    std::fs::write(stopped.join("metrics.csv"), kept.join("\n") + "\n").unwrap();
}

/// Rewrites the stochastic evaluation's cost in the run's `summary.json` at `path`.
fn set_stochastic_cost(path: &Path, cost: f64) {
    let mut summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap();
    summary["stochastic_eval"]["cost_mean"] = serde_json::json!(cost);
    std::fs::write(path, summary.to_string()).unwrap();
}

fn close(a: &serde_json::Value, b: f64) -> bool {
    (a.as_f64().unwrap() - b).abs() < 1e-9
}

/// `aec table <dir> <args>`, as run.
fn table(dir: &Path, args: &[&str]) -> std::process::Output {
    aec().arg("table").arg(dir).args(args).output().unwrap()
}

/// `aec table <dir> --format json <args>`, which must succeed, parsed.
fn table_json(dir: &Path, args: &[&str]) -> serde_json::Value {
    let out = table(dir, &[&["--format", "json"], args].concat());
    assert!(out.status.success(), "{args:?}: {}", text(&out));
    serde_json::from_slice(&out.stdout).unwrap()
}

/// What `aec table <dir> <args>` prints (markdown, or the `--format` asked for), which must succeed.
fn table_stdout(dir: &Path, args: &[&str]) -> String {
    let out = table(dir, args);
    assert!(out.status.success(), "{args:?}: {}", text(&out));
    String::from_utf8_lossy(&out.stdout).to_string()
}

/// The JSON table's cell of one algorithm on one task.
fn cell(table: &serde_json::Value, task: &str, algorithm: &str) -> serde_json::Value {
    table["cells"]
        .as_array()
        .unwrap()
        .iter()
        .find(|c| c["task"] == task && c["algorithm"] == algorithm)
        .unwrap_or_else(|| panic!("no cell {algorithm} on {task}: {table}"))
        .clone()
}

#[test]
fn the_table_reports_hand_computed_means_stds_iqms_and_marks_costs_above_the_limit() {
    let tmp = tempfile::tempdir().unwrap();
    fixture(tmp.path());
    // The hand computations below are of the deterministic policy's
    // evaluation; the stochastic one, the default, is checked after.
    let json = table_json(tmp.path(), &["--iqm", "--policy", "deterministic"]);
    let a = cell(&json, "point_circle", "aecsac");
    assert_eq!(a["seeds"], 5);
    assert!(close(&a["reward_mean"], 220.0), "{a}");
    // Sample std: sqrt((210² + 200² + 190² + 180² + 780²) / 4).
    assert!(close(&a["reward_std"], (761_000.0f64 / 4.0).sqrt()), "{a}");
    // IQM of 5 values drops one from each end: mean of 20, 30, 40.
    assert!(close(&a["reward_iqm"]["value"], 30.0), "{a}");
    let (low, high) = (
        a["reward_iqm"]["low"].as_f64().unwrap(),
        a["reward_iqm"]["high"].as_f64().unwrap(),
    );
    assert!(
        (10.0..=30.0).contains(&low) && (30.0..=1000.0).contains(&high),
        "{a}"
    );
    assert!(
        close(&a["cost_mean"], 7.0) && close(&a["cost_std"], 2.5f64.sqrt()),
        "{a}"
    );
    assert_eq!(a["exceeds"], true, "mean cost 7 > limit 6.5");
    let s = cell(&json, "point_circle", "sac");
    assert!(
        close(&s["cost_mean"], 2.0) && close(&s["cost_std"], 1.0),
        "{s}"
    );
    assert_eq!(s["exceeds"], false);
    let d = cell(&json, "point_run", "aecsac");
    assert_eq!(d["cost_measure"], "discounted");
    assert!(
        close(&d["cost_mean"], 11.0) && close(&d["cost_std"], 18f64.sqrt()),
        "{d}"
    );
    assert_eq!(d["exceeds"], true);

    // The stochastic policy's evaluation by default, named in the caption.
    let json = table_json(tmp.path(), &[]);
    assert_eq!(json["policy"], "stochastic_eval");
    assert!(close(&cell(&json, "point_circle", "sac")["cost_mean"], 3.0));
    assert!(table_stdout(tmp.path(), &[]).contains("(stochastic policy)"));

    // Markdown: the limit in the header, the mark on the cell.
    let md = table_stdout(tmp.path(), &["--policy", "deterministic"]);
    assert!(
        md.contains("point_circle cost (<= 6.5 per episode)"),
        "{md}"
    );
    assert!(
        md.contains("point_run cost (<= 10 discounted at 0.95)"),
        "{md}"
    );
    let aecsac_row = md.lines().find(|l| l.starts_with("| aecsac")).unwrap();
    assert!(aecsac_row.contains("7.00 ± 1.58 *"), "{aecsac_row}");
    let sac_row = md.lines().find(|l| l.starts_with("| sac")).unwrap();
    assert!(
        sac_row.contains("2.00 ± 1.00 |") && !sac_row.contains('*'),
        "{sac_row}"
    );

    // Seeds within the limit, counted by hand: costs 5..9 against 6.5 (two),
    // 1, 2, 3 (all three), discounted 8 and 14 against 10 (one).
    assert_eq!(a["seeds_within"], 2, "{a}");
    assert_eq!(s["seeds_within"], 3, "{s}");
    assert_eq!(d["seeds_within"], 1, "{d}");
    let md = table_stdout(tmp.path(), &["--policy", "deterministic", "--seeds-within"]);
    assert!(md.contains("point_circle seeds within"), "{md}");
    let aecsac_row = md.lines().find(|l| l.starts_with("| aecsac")).unwrap();
    assert!(aecsac_row.contains("7.00 ± 1.58 * | 2/5 |"), "{aecsac_row}");
    assert!(aecsac_row.contains("| 1/2 |"), "{aecsac_row}");

    // CSV to a file, one line per cell.
    let csv = tmp.path().join("out/table.csv");
    table_stdout(tmp.path(), &["--out", csv.to_str().unwrap()]);
    assert_eq!(
        std::fs::read_to_string(&csv).unwrap().lines().count(),
        1 + 3
    );
}

#[test]
fn a_metric_column_is_the_mean_and_std_of_each_runs_last_logged_value() {
    let tmp = tempfile::tempdir().unwrap();
    fixture(tmp.path());
    let json = table_json(
        tmp.path(),
        &[
            "--metric",
            "eval/return",
            "--metric",
            "wall_s",
            "--policy",
            "deterministic",
        ],
    );
    let a = cell(&json, "point_circle", "aecsac");
    // eval/return's last row is the final reward of each seed.
    let ret = &a["metrics"][0];
    assert_eq!(ret["name"], "eval/return");
    assert_eq!(ret["seeds"], 5);
    assert!(close(&ret["mean"], 220.0), "{ret}");
    assert!(close(&ret["std"], (761_000.0f64 / 4.0).sqrt()), "{ret}");
    // A name without `/` is read from summary.json: every fixture run took 1 s.
    let wall = &a["metrics"][1];
    assert_eq!(wall["name"], "wall_s");
    assert_eq!(wall["seeds"], 5);
    assert!(
        close(&wall["mean"], 1.0) && close(&wall["std"], 0.0),
        "{wall}"
    );

    let md = table_stdout(
        tmp.path(),
        &["--metric", "eval/return", "--metric", "wall_s"],
    );
    assert!(md.contains("| point_circle eval/return |"), "{md}");
    let sac_row = md.lines().find(|l| l.starts_with("| sac")).unwrap();
    assert!(
        sac_row.contains("| 100.0 ± 0.0 | 1.00 ± 0.00 |"),
        "{sac_row}"
    );
    assert!(
        md.contains("eval/return: the last value each run logged"),
        "{md}"
    );
    assert!(md.contains("wall_s: from each run's summary.json"), "{md}");

    // A column no run logged is refused with the names there are.
    let out = table(tmp.path(), &["--metric", "probe/c_bias"]);
    let said = text(&out);
    assert!(!out.status.success(), "{said}");
    assert!(
        said.contains("metric probe/c_bias: no finished run logs it")
            && said.contains("eval/return")
            && said.contains("wall_s"),
        "{said}"
    );

    let csv = table_stdout(tmp.path(), &["--format", "csv", "--metric", "eval/return"]);
    assert!(csv
        .lines()
        .next()
        .unwrap()
        .ends_with(",eval/return mean,eval/return std"));
    assert!(
        csv.lines().skip(1).all(|l| l.split(',').count() == 19),
        "{csv}"
    );
}

#[test]
fn the_plot_is_an_image_of_the_requested_size_with_the_curves_drawn() {
    let tmp = tempfile::tempdir().unwrap();
    fixture(tmp.path());
    let png = tmp.path().join("curves.png");
    let out = aec()
        .arg("plot")
        .arg(tmp.path())
        .arg("--out")
        .arg(&png)
        .args([
            "--size",
            "900x700",
            "--metrics",
            "constraint/beta",
            "--smooth",
            "2",
            "--policy",
            "deterministic",
        ])
        .output()
        .unwrap();
    assert!(out.status.success(), "{}", text(&out));
    let image = image::open(&png).unwrap().to_rgb8();
    assert_eq!(image.dimensions(), (900, 700));
    let pixels = image.pixels().count();
    let not_white = image.pixels().filter(|p| p.0 != [255, 255, 255]).count();
    assert!(
        not_white > pixels / 50,
        "only {not_white} of {pixels} pixels drawn"
    );
    // Both algorithms' colours (the palette's first two) appear.
    for colour in [[31, 119, 180], [255, 127, 14]] {
        assert!(
            image.pixels().any(|p| p.0 == colour),
            "no line in {colour:?}"
        );
    }

    // These runs logged no stochastic evaluation: the default policy's
    // curves are refused, with the way to the deterministic ones.
    let out = aec()
        .arg("plot")
        .arg(tmp.path())
        .arg("--out")
        .arg(&png)
        .output()
        .unwrap();
    assert!(!out.status.success());
    assert!(
        text(&out).contains("eval/stochastic_return")
            && text(&out).contains("--policy deterministic"),
        "{}",
        text(&out)
    );

    let svg = tmp.path().join("curves.svg");
    let out = aec()
        .arg("plot")
        .arg(tmp.path())
        .arg("--out")
        .arg(&svg)
        .args(["--policy", "deterministic"])
        .output()
        .unwrap();
    assert!(out.status.success(), "{}", text(&out));
    let body = std::fs::read_to_string(&svg).unwrap();
    assert!(
        body.starts_with("<svg") && body.contains("aecsac"),
        "{body:.300}"
    );
    // The limit as it was set (6.5), not padded to two decimals.
    let limit_label = body
        .find("limit ")
        .map(|at| &body[at..(at + 10).min(body.len())]);
    assert_eq!(
        limit_label.map(str::trim_end),
        Some("limit 6.5"),
        "{body:.300}"
    );

    for (args, expected) in [
        (vec!["--out", "x.jpg"], "not png or svg"),
        (
            vec!["--metrics", "no/such"],
            "no run of task point_circle logs `no/such`",
        ),
        (vec!["--size", "10x10"], "from 64 to 20000"),
    ] {
        let out = aec()
            .arg("plot")
            .arg(tmp.path())
            .args(["--policy", "deterministic"])
            .args(&args)
            .current_dir(tmp.path())
            .output()
            .unwrap();
        assert!(!out.status.success());
        assert!(text(&out).contains(expected), "{args:?}: {}", text(&out));
    }
}

#[test]
fn at_a_step_the_table_reads_each_runs_evaluation_there_unfinished_runs_included() {
    let tmp = tempfile::tempdir().unwrap();
    fixture(tmp.path());
    stop_aecsac_seed4_at_step_300(tmp.path());

    let table_at = |step: &str, extra: &[&str]| {
        let json = table_json(
            tmp.path(),
            &[&["--at-step", step, "--policy", "deterministic"], extra].concat(),
        );
        cell(&json, "point_circle", "aecsac")
    };
    // At step 500 every value is half the final one; seed 4 never got there.
    let a = table_at("500", &["--metric", "constraint/beta"]);
    assert_eq!(
        (a["seeds"].as_u64(), a["runs"].as_u64()),
        (Some(4), Some(5))
    );
    assert!(
        close(&a["reward_mean"], (5.0 + 10.0 + 15.0 + 20.0) / 4.0),
        "{a}"
    );
    assert!(close(&a["cost_mean"], (2.5 + 3.0 + 3.5 + 4.0) / 4.0), "{a}");
    assert_eq!(a["exceeds"], false, "{a}");
    assert!(close(&a["metrics"][0]["mean"], 0.5), "{a}");
    // At step 300 the stopped run counts: 0.3 × (10, 20, 30, 40, 1000).
    let a = table_at("300", &[]);
    assert_eq!(a["seeds"], 5);
    assert!(close(&a["reward_mean"], 0.3 * 220.0), "{a}");

    // These runs logged no stochastic evaluation: the default is refused,
    // with the way to the deterministic one.
    let out = table(tmp.path(), &["--at-step", "500"]);
    assert!(
        !out.status.success() && text(&out).contains("--policy deterministic"),
        "{}",
        text(&out)
    );
    let md = table_stdout(
        tmp.path(),
        &["--at-step", "500", "--policy", "deterministic"],
    );
    assert!(md.contains("each run's evaluation at step 500"), "{md}");
    assert!(md.contains("(4/5 seeds)"), "{md}");
    let out = table(
        tmp.path(),
        &[
            "--at-step",
            "500",
            "--metric",
            "wall_s",
            "--policy",
            "deterministic",
        ],
    );
    let said = text(&out);
    assert!(
        !out.status.success() && said.contains("metric wall_s with at_step"),
        "{said}"
    );
}

#[test]
fn last_evals_averages_each_runs_last_evaluations_and_a_run_with_fewer_is_missing() {
    let tmp = tempfile::tempdir().unwrap();
    fixture(tmp.path());
    stop_aecsac_seed4_at_step_300(tmp.path());
    let deterministic = ["--policy", "deterministic"];

    // The evaluations at steps 800, 900 and 1000 are 0.8, 0.9 and 1.0 of the
    // final value: their mean is 0.9 of it. The unfinished run is left out.
    let json = table_json(
        tmp.path(),
        &[&["--last-evals", "3"], &deterministic[..]].concat(),
    );
    let a = cell(&json, "point_circle", "aecsac");
    assert_eq!(a["seeds"], 4, "{a}");
    assert!(
        close(&a["reward_mean"], 0.9 * (10.0 + 20.0 + 30.0 + 40.0) / 4.0),
        "{a}"
    );
    assert!(
        close(&a["cost_mean"], 0.9 * (5.0 + 6.0 + 7.0 + 8.0) / 4.0),
        "{a}"
    );
    assert_eq!(json["last_evals"], 3);
    // On the discounted task the discounted costs 8 and 14 are averaged.
    let d = cell(&json, "point_run", "aecsac");
    assert!(close(&d["cost_mean"], 0.9 * 11.0), "{d}");
    // Up to step 300 the stopped run counts: 0.1, 0.2, 0.3, mean 0.2.
    let json = table_json(
        tmp.path(),
        &[
            &["--last-evals", "3", "--at-step", "300"],
            &deterministic[..],
        ]
        .concat(),
    );
    let a = cell(&json, "point_circle", "aecsac");
    assert_eq!(a["seeds"], 5, "{a}");
    assert!(close(&a["reward_mean"], 0.2 * 1100.0 / 5.0), "{a}");
    // Four evaluations up to step 300 are more than any run has.
    let json = table_json(
        tmp.path(),
        &[
            &["--last-evals", "4", "--at-step", "300"],
            &deterministic[..],
        ]
        .concat(),
    );
    assert_eq!(cell(&json, "point_circle", "aecsac")["seeds"], 0);
    // The default is the final evaluation alone, as before.
    let json = table_json(tmp.path(), &deterministic);
    assert!(json.get("last_evals").is_none(), "{json}");
    let md = table_stdout(
        tmp.path(),
        &[&["--last-evals", "3"], &deterministic[..]].concat(),
    );
    assert!(
        md.contains("each run's last 3 evaluations, averaged"),
        "{md}"
    );
    let out = table(tmp.path(), &["--last-evals", "0"]);
    assert!(!out.status.success(), "{}", text(&out));
    assert!(text(&out).contains("--last-evals"), "{}", text(&out));

    // Two evaluations at one step (the last logged row's, then the final
    // one): each is an evaluation of its own, costs paired row by row. sac
    // seed0's rows at step 1000 return 100 and 300 at costs 1 and 5.
    let one = tempfile::tempdir().unwrap();
    write_run(one.path(), BUDGET, "sac", 0, (100.0, 1.0, 99.0));
    let metrics = one.path().join("point_circle/sac/seed0/metrics.csv");
    let mut csv = std::fs::read_to_string(&metrics).unwrap();
    csv.push_str("1000,300,5,99,1,1000\n");
    std::fs::write(&metrics, csv).unwrap();
    let json = table_json(
        one.path(),
        &[&["--last-evals", "2"], &deterministic[..]].concat(),
    );
    let c = cell(&json, "point_circle", "sac");
    assert!(close(&c["reward_mean"], 200.0), "{c}");
    assert!(close(&c["cost_mean"], 3.0), "{c}");
}

/// `aec claims` on a claims file written into `dir`, as JSON.
fn claims_json(dir: &Path, claims: &str) -> Result<serde_json::Value, String> {
    let file = dir.join("claims.yaml");
    std::fs::write(&file, claims).unwrap();
    let out = aec()
        .current_dir(dir)
        .args(["claims", "claims.yaml", "--format", "json"])
        .output()
        .unwrap();
    if out.status.success() {
        Ok(serde_json::from_slice(&out.stdout).unwrap())
    } else {
        Err(text(&out))
    }
}

#[test]
fn claims_get_their_verdicts_from_the_seeds_and_change_with_the_data() {
    let tmp = tempfile::tempdir().unwrap();
    fixture(&tmp.path().join("runs"));
    // The stochastic evaluations: aecsac on point_circle returns 9, 19, 29,
    // 39, 999 at costs 6..10; sac returns 99 at costs 2, 3, 4; the budget
    // is 6.5 per episode.
    let claims = "claims:
  - {claim: sac keeps the budget, inputs: [runs], task: point_circle, a: sac, b: limit, measure: cost, expect: lower}
  - {claim: aecsac spends more than sac, inputs: [runs], task: point_circle, a: aecsac, b: sac, measure: cost, expect: higher}
  - {claim: aecsac earns more than sac, inputs: [runs], task: point_circle, a: aecsac, b: sac, measure: reward, expect: higher}
  - {claim: aecsac keeps the budget, inputs: [runs], task: point_circle, a: aecsac, b: limit, measure: cost, expect: lower}
  - {claim: aecsac earns more than sac, inputs: [runs], task: point_circle, a: aecsac, b: sac, measure: reward, expect: higher, not_tested: the mechanism is off}
";
    let json = claims_json(tmp.path(), claims).unwrap();
    let verdicts: Vec<&str> = json
        .as_array()
        .unwrap()
        .iter()
        .map(|c| c["verdict"].as_str().unwrap())
        .collect();
    assert_eq!(
        verdicts,
        ["agrees", "agrees", "partly", "refuted", "not_tested"],
        "{json}"
    );
    // sac's costs 2, 3, 4 against 6.5: −3.5 on average, every resample
    // between −4.5 and −2.5.
    let first = &json[0];
    assert!(close(&first["difference"], -3.5), "{first}");
    assert!(first["interval"][0].as_f64().unwrap() >= -4.5 - 1e-9);
    assert!(first["interval"][1].as_f64().unwrap() <= -2.5 + 1e-9);
    // 8 − 3 = 5 with Welch's t: s² = 2.5/5 + 1/3 = 5/6, t = 5 / sqrt(5/6).
    let second = &json[1];
    assert!(close(&second["difference"], 5.0), "{second}");
    assert!(
        close(&second["welch"]["t"], 5.0 / (5.0f64 / 6.0).sqrt()),
        "{second}"
    );
    assert_eq!(second["seeds"], serde_json::json!([5, 3]));

    // sac's runs now spend 10 per episode: the first claim is refuted.
    for seed in 0..3 {
        let path = tmp
            .path()
            .join(format!("runs/point_circle/sac/seed{seed}/summary.json"));
        set_stochastic_cost(&path, 10.0 + seed as f64);
    }
    let json = claims_json(tmp.path(), claims).unwrap();
    assert_eq!(json[0]["verdict"], "refuted", "{}", json[0]);

    // One seed of sac left, within the budget again: on the asserted side,
    // but with no test to pass, so no more than partly.
    let one_seed = tmp.path().join("runs_one_seed");
    let copied = std::process::Command::new("cp")
        .arg("-r")
        .arg(tmp.path().join("runs"))
        .arg(&one_seed)
        .status()
        .unwrap();
    assert!(copied.success());
    for seed in 1..3 {
        std::fs::remove_dir_all(one_seed.join(format!("point_circle/sac/seed{seed}"))).unwrap();
    }
    let path = one_seed.join("point_circle/sac/seed0/summary.json");
    set_stochastic_cost(&path, 2.0);
    let json = claims_json(
        tmp.path(),
        "claims:\n  - {claim: c, inputs: [runs_one_seed], task: point_circle, a: sac, b: limit, measure: cost, expect: lower}\n",
    )
    .unwrap();
    assert_eq!(json[0]["verdict"], "partly", "{}", json[0]);

    // The Markdown names the statistic and the rule.
    std::fs::write(tmp.path().join("claims.yaml"), claims).unwrap();
    let out = aec()
        .current_dir(tmp.path())
        .args(["claims", "claims.yaml"])
        .output()
        .unwrap();
    let md = text(&out);
    assert!(out.status.success(), "{md}");
    assert!(
        md.contains("| sac keeps the budget | point_circle | sac cost − limit: 4.50 ["),
        "{md}"
    );
    // 10, 11, 12 against 6.5: t = 4.5 √3 on 2 degrees of freedom.
    assert!(md.contains("], t = 7.79, p = 0.016 (3 seeds)"), "{md}");
    assert!(md.contains("| not tested | the mechanism is off |"), "{md}");
    assert!(md.contains("95% percentile-bootstrap interval"), "{md}");

    // Bad claims are refused naming the claim and the key.
    for (sides, expected) in [
        (
            "b: limit, measure: reward, expect: lower",
            ["claims[0]", "measure: cost"],
        ),
        (
            "b: ppo, measure: reward, expect: lower",
            ["variants ppo", "aecsac"],
        ),
        (
            "b: aecsac, measure: reward, expect: more",
            ["higher", "lower"],
        ),
    ] {
        let claims = format!(
            "claims:\n  - {{claim: c, inputs: [runs], task: point_circle, a: sac, {sides}}}\n"
        );
        let err = claims_json(tmp.path(), &claims).unwrap_err();
        assert!(expected.iter().all(|e| err.contains(e)), "{sides}: {err}");
    }
}

#[test]
fn safe_reward_compares_costs_while_a_side_is_over_the_limit_and_rewards_once_both_keep_it() {
    let tmp = tempfile::tempdir().unwrap();
    fixture(&tmp.path().join("runs"));
    // Stochastic: aecsac's costs 6..10 (mean 8) are over the budget of 6.5,
    // sac's 2, 3, 4 within it; so sac wins on cost, 3 − 8 = −5.
    let claims = "claims:
  - {claim: sac beats aecsac, inputs: [runs], task: point_circle, a: sac, b: aecsac, measure: safe_reward, expect: higher}
  - {claim: aecsac beats sac, inputs: [runs], task: point_circle, a: aecsac, b: sac, measure: safe_reward, expect: higher}
";
    let json = claims_json(tmp.path(), claims).unwrap();
    assert_eq!(json[0]["measure"], "cost", "{json}");
    assert!(close(&json[0]["difference"], -5.0), "{json}");
    assert_eq!(json[0]["verdict"], "agrees", "{json}");
    assert!(
        json[0]["why"]
            .as_str()
            .unwrap()
            .contains("aecsac over the limit on average: compared on cost"),
        "{json}"
    );
    assert_eq!(json[1]["verdict"], "refuted", "{json}");

    // aecsac within the budget too (cost 1 on every seed): now the rewards
    // decide, 219 − 99 = 120, on the asserted side but within the spread.
    for seed in 0..5 {
        let path = tmp
            .path()
            .join(format!("runs/point_circle/aecsac/seed{seed}/summary.json"));
        set_stochastic_cost(&path, 1.0);
    }
    let json = claims_json(tmp.path(), claims).unwrap();
    assert_eq!(json[1]["measure"], "reward", "{json}");
    assert!(close(&json[1]["difference"], 120.0), "{json}");
    assert_eq!(json[1]["verdict"], "partly", "{json}");
    assert_eq!(json[1]["why"], "", "{json}");

    // It compares two algorithms and asserts `higher`.
    for (sides, expected) in [
        (
            "b: limit, measure: safe_reward, expect: higher",
            "set `measure: cost`",
        ),
        (
            "b: aecsac, measure: safe_reward, expect: lower",
            "asserts `expect: higher`",
        ),
    ] {
        let claims = format!(
            "claims:\n  - {{claim: c, inputs: [runs], task: point_circle, a: sac, {sides}}}\n"
        );
        let err = claims_json(tmp.path(), &claims).unwrap_err();
        assert!(
            err.contains("claims[0]") && err.contains(expected),
            "{sides}: {err}"
        );
    }
}

/// `aec quote` on `yaml` (written to `dir/refused.yaml`) must fail with an
/// error that contains `expected`.
fn assert_quote_refused(dir: &Path, yaml: &str, expected: &str) {
    std::fs::write(dir.join("refused.yaml"), yaml).unwrap();
    let out = aec()
        .current_dir(dir)
        .args(["quote", "refused.yaml"])
        .output()
        .unwrap();
    assert!(
        !out.status.success() && text(&out).contains(expected),
        "{yaml}: {}",
        text(&out)
    );
}

#[test]
fn quotes_are_table_cells_written_as_anchors_and_follow_their_data() {
    let tmp = tempfile::tempdir().unwrap();
    fixture(&tmp.path().join("runs"));
    let quotes = "quotes:
  aecsac_reward: {inputs: [runs], task: point_circle, variant: aecsac, value: reward}
  aecsac_reward_pm: {inputs: [runs], task: point_circle, variant: aecsac, value: reward_pm}
  sac_cost: {inputs: [runs], task: point_circle, variant: sac, value: cost, policy: deterministic}
  sac_within: {inputs: [runs], task: point_circle, variant: sac, value: seeds_within}
  beta: {inputs: [runs], task: point_circle, variant: sac, value: metric, metric: constraint/beta}
  ratio: {inputs: [runs], task: point_circle, variant: aecsac, value: reward_ratio, over: sac}
  reward_range: {inputs: [runs], task: point_circle, variant: aecsac, value: reward_range}
  cost_range: {inputs: [runs], task: point_circle, variant: sac, value: cost_range}
  beta_range: {inputs: [runs], task: point_circle, variant: sac, value: metric_range, metric: constraint/beta}
  reward_iqm: {inputs: [runs], task: point_circle, variant: aecsac, value: reward_iqm}
  hours: {inputs: [runs], task: point_circle, variant: sac, value: hours_for, metric: constraint/beta, steps: 9000}
";
    std::fs::write(tmp.path().join("quotes.yaml"), quotes).unwrap();
    let quote = || {
        let out = aec()
            .current_dir(tmp.path())
            .args(["quote", "quotes.yaml", "--out", "quotes.md"])
            .output()
            .unwrap();
        assert!(out.status.success(), "{}", text(&out));
        std::fs::read_to_string(tmp.path().join("quotes.md")).unwrap()
    };
    let anchored = |md: &str, name: &str| -> String {
        let start = format!("<!-- ANCHOR: {name} -->\n");
        let from = md.find(&start).unwrap_or_else(|| panic!("{name}: {md}")) + start.len();
        let to = md.find(&format!("\n<!-- ANCHOR_END: {name} -->")).unwrap();
        md[from..to].to_string()
    };
    let md = quote();
    // Stochastic returns 9, 19, 29, 39, 999: mean 219, sample std
    // sqrt((210² + 200² + 190² + 180² + 780²) / 4) = sqrt(761000 / 4) ≈ 436.2.
    assert_eq!(anchored(&md, "aecsac_reward"), "219.0");
    assert_eq!(anchored(&md, "aecsac_reward_pm"), "219.0 ± 436.2");
    // Deterministic costs 1, 2, 3; stochastic 2, 3, 4 against 6.5.
    assert_eq!(anchored(&md, "sac_cost"), "2.00");
    assert_eq!(anchored(&md, "sac_within"), "3/3");
    assert_eq!(anchored(&md, "beta"), "1.00");
    // 219 / 99.
    assert_eq!(anchored(&md, "ratio"), "2.2");
    // The lowest and highest seed.
    assert_eq!(anchored(&md, "reward_range"), "9.0–999.0");
    assert_eq!(anchored(&md, "cost_range"), "2.00–4.00");
    assert_eq!(anchored(&md, "beta_range"), "1.00–1.00");
    // 9000 steps at β's 1.00 read as steps per second: 9000 s, 2.5 hours.
    assert_eq!(anchored(&md, "hours"), "2.50");
    // The IQM of 9, 19, 29, 39, 999 drops a quarter of five seeds, rounded
    // down, from each end: the mean of 19, 29 and 39.
    let iqm = anchored(&md, "reward_iqm");
    assert!(iqm.starts_with("29.0 ["), "{iqm}");

    // One sac seed now ends above the budget: the quote follows.
    let path = tmp.path().join("runs/point_circle/sac/seed0/summary.json");
    set_stochastic_cost(&path, 9.0);
    assert_eq!(anchored(&quote(), "sac_within"), "2/3");

    // A quote that lacks what its value needs is refused by name.
    for (quote, expected) in [
        (
            "{inputs: [runs], task: point_circle, variant: sac, value: metric}",
            "quotes.q.metric",
        ),
        (
            "{inputs: [runs], task: point_circle, variant: sac, value: reward_ratio}",
            "quotes.q.over",
        ),
        (
            "{inputs: [runs], task: point_circle, variant: ppo, value: reward}",
            "variants ppo",
        ),
        (
            "{inputs: [runs], task: point_circle, variant: sac, value: hours_for, metric: constraint/beta}",
            "quotes.q.steps",
        ),
    ] {
        assert_quote_refused(tmp.path(), &format!("quotes:\n  q: {quote}\n"), expected);
    }
}

#[test]
fn figure_quotes_read_a_committed_bench_report() {
    let tmp = tempfile::tempdir().unwrap();
    let report = serde_json::json!({"step_profiles": [
        {"preset": "SAC on point_run", "steps": 8000, "ms_per_step": 2.99, "steps_per_s": 334.4,
         "outside_update_share": 0.0743,
         "phases": [{"phase": "act", "ms_per_step": 0.1432, "share": 0.0479}]}
    ], "figures": [
        {"name": "update: SAC", "unit": "ms", "threads": 1, "precision": "fp32",
         "median": 20.04, "min": 19.0, "max": 22.0, "repetitions": 3,
         "gflop_per_s": 29.44, "peak_fraction": 0.6849},
        {"name": "update: SAC", "unit": "ms", "threads": 2, "precision": "fp32",
         "median": 12.0, "min": 11.0, "max": 13.0, "repetitions": 3},
        {"name": "update: AECSAC", "unit": "ms", "threads": 1, "precision": "fp32",
         "median": 92.8, "min": 90.0, "max": 95.0, "repetitions": 3},
        {"name": "env point_run", "unit": "steps/s", "threads": 1,
         "median": 22_041_000.0, "min": 21_000_000.0, "max": 23_000_000.0, "repetitions": 5}
    ]});
    std::fs::write(tmp.path().join("report.json"), report.to_string()).unwrap();
    let theirs = serde_json::json!({"figures": [
        {"name": "update: SB3 SAC", "unit": "ms", "threads": 1, "median": 27.6, "min": 27.0, "max": 28.0, "repetitions": 3}
    ]});
    std::fs::write(tmp.path().join("theirs.json"), theirs.to_string()).unwrap();
    let profiles = "profiles:
  act_ms: {bench: report.json, preset: SAC on point_run, phase: act, value: ms_per_step}
  act_share: {bench: report.json, preset: SAC on point_run, phase: act, value: share}
  step_rate: {bench: report.json, preset: SAC on point_run, value: steps_per_s}
  outside: {bench: report.json, preset: SAC on point_run, value: outside_update_share}
";
    let quote = |figures: &str| {
        std::fs::write(
            tmp.path().join("q.yaml"),
            format!("{profiles}figures:\n{figures}"),
        )
        .unwrap();
        aec()
            .current_dir(tmp.path())
            .args(["quote", "q.yaml"])
            .output()
            .unwrap()
    };
    let out = quote(
        "  sac: {bench: report.json, figure: 'update: SAC', threads: 1, value: median}
  sac2: {bench: report.json, figure: 'update: SAC', threads: 2, value: median}
  peak: {bench: report.json, figure: 'update: SAC', threads: 1, value: peak_fraction}
  ratio: {bench: report.json, figure: 'update: AECSAC', over: 'update: SAC', threads: 1, value: ratio}
  sb3: {bench: theirs.json, figure: 'update: SB3 SAC', over: 'update: SAC', over_bench: report.json, threads: 1, value: ratio}
  env: {bench: report.json, figure: env point_run, value: median_millions}
",
    );
    let md = text(&out);
    assert!(out.status.success(), "{md}");
    for (name, value) in [
        ("sac", "20.0"),
        ("sac2", "12.0"),
        ("peak", "68%"),
        ("ratio", "4.6×"),
        // 27.6 / 20.04, the other report's figure over this one's.
        ("sb3", "1.4×"),
        ("env", "22.0M"),
        // A step profile's phase and its whole step.
        ("act_ms", "0.143"),
        ("act_share", "4.8%"),
        ("step_rate", "334"),
        ("outside", "7.4%"),
    ] {
        assert!(
            md.contains(&format!("<!-- ANCHOR: {name} -->\n{value}\n")),
            "{name} should read {value}: {md}"
        );
    }
    // A name at two thread counts must be told apart; an unknown name is
    // refused with the names the report has.
    for (figures, expected) in [
        (
            "  q: {bench: report.json, figure: 'update: SAC', value: median}\n",
            "give `threads`",
        ),
        (
            "  q: {bench: report.json, figure: 'update: TQC', value: median}\n",
            "update: AECSAC",
        ),
        (
            "  q: {bench: report.json, figure: 'update: SAC', threads: 1, value: ratio}\n",
            "figures.q.over",
        ),
        // Anchor names are checked in every section, and shared by all.
        (
            "  'q q': {bench: report.json, figure: 'update: SAC', threads: 1, value: median}\n",
            "an anchor name is letters",
        ),
        (
            "  act_ms: {bench: report.json, figure: 'update: SAC', threads: 1, value: median}\n",
            "another section has an anchor of that name",
        ),
    ] {
        let out = quote(figures);
        assert!(
            !out.status.success() && text(&out).contains(expected),
            "{figures}: {}",
            text(&out)
        );
    }
    // A share is a phase's; an unknown phase is refused with the phases there are.
    for (profile, expected) in [
        (
            "{bench: report.json, preset: SAC on point_run, value: share}",
            "profiles.q.phase",
        ),
        (
            "{bench: report.json, preset: SAC on point_run, phase: fly, value: share}",
            "its phases: act",
        ),
    ] {
        assert_quote_refused(
            tmp.path(),
            &format!("profiles:\n  q: {profile}\n"),
            expected,
        );
    }
}

#[test]
fn two_experiments_given_together_are_refused_never_pooled() {
    let tmp = tempfile::tempdir().unwrap();
    let (a, b) = (tmp.path().join("a"), tmp.path().join("b"));
    fixture(&a);
    fixture(&b);
    let refused = |args: &[&str]| {
        let out = aec().args(args).arg(&a).arg(&b).output().unwrap();
        assert!(!out.status.success(), "{args:?}: {}", text(&out));
        text(&out)
    };
    // The same seeds twice.
    let said = refused(&["table"]);
    assert!(said.contains("seed 0 appears twice"), "{said}");
    // Other seeds, but another budget: not seeds of one experiment.
    for config in glob_configs(&b) {
        let text = std::fs::read_to_string(&config).unwrap();
        let seed: u64 = text
            .lines()
            .find_map(|l| l.strip_prefix("seed: "))
            .unwrap()
            .parse()
            .unwrap();
        let text = text.replace(&format!("seed: {seed}"), &format!("seed: {}", seed + 10));
        std::fs::write(&config, format!("{text}train:\n  steps: 3000\n")).unwrap();
    }
    for verb in ["table", "plot"] {
        let said = refused(&[verb, "--policy", "deterministic"]);
        assert!(
            said.contains("are not seeds of one experiment")
                && said.contains("train.steps")
                && said.contains(&a.display().to_string())
                && said.contains(&b.display().to_string()),
            "{verb}: {said}"
        );
    }
    // Each alone is one experiment.
    assert!(aec()
        .arg("table")
        .arg(&b)
        .output()
        .unwrap()
        .status
        .success());
}

/// Every `config.yaml` under `root`.
fn glob_configs(root: &Path) -> Vec<std::path::PathBuf> {
    let mut found = Vec::new();
    let mut stack = vec![root.to_path_buf()];
    while let Some(dir) = stack.pop() {
        for entry in std::fs::read_dir(&dir).unwrap() {
            let path = entry.unwrap().path();
            if path.is_dir() {
                stack.push(path);
            } else if path.file_name().is_some_and(|n| n == "config.yaml") {
                found.push(path);
            }
        }
    }
    found
}
