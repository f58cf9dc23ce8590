//! What the constraint head bounds: the cost discount, the source of Ĵc and
//! the limit on it, checked against hand-computed values.

use aec_agents::{ConstraintConfig, ConstraintHead, JcSource};
use aec_core::{AgentSpec, BoxSpace, BuildContext, CostLimit, EpisodeCost, Metrics, ReplayBuffer};
use tch::Tensor;

fn spec(limit: CostLimit, episode_steps: usize) -> AgentSpec {
    AgentSpec {
        observation_space: BoxSpace::uniform(2, -f32::INFINITY, f32::INFINITY),
        action_space: BoxSpace::uniform(1, -1.0, 1.0),
        cost_limit: Some(limit),
        max_episode_steps: Some(episode_steps),
        seed: 0,
        precision: aec_core::Precision::Fp32,
        train_steps: 100_000,
        envs: 1,
    }
}

fn head(yaml: &str, spec: &AgentSpec) -> aec_core::Result<ConstraintHead> {
    aec_plugins::link_all();
    let config: ConstraintConfig = serde_yaml_ng::from_str(yaml).unwrap();
    ConstraintHead::new(&config, &BuildContext::new("agent.cost_critic"), spec, 0.95)
}

const SMALL: &str = "ensemble: {type: mlp, members: 2, hidden: [8]}";

#[test]
fn a_per_episode_budget_is_bounded_on_recent_episodes_at_its_own_scale() {
    let spec = spec(CostLimit::per_episode(50.0), 500);
    let mut head = head(
        &format!("{{{SMALL}, multiplier: {{type: lagrangian, lr: 1.0}}, jc_every: 1, recent_episodes: 2}}"),
        &spec,
    )
    .unwrap();
    let measure = head.measure().clone();
    assert_eq!(
        measure.source,
        JcSource::RecentEpisodes,
        "auto resolves by the kind"
    );
    assert_eq!(measure.gamma, 0.95, "the agent's γ for a budget");
    assert_eq!(
        measure.bound, 50.0,
        "the budget itself, not a converted bound"
    );
    // (1 − 0.95^500)/(0.05 · 500), by hand: 0.95^500 ≈ 7.3e-12, so 1/25.
    assert!((measure.multiplier_scale - 0.04).abs() < 1e-9);
    assert!(head.warnings().is_empty());

    for cost in [100.0, 200.0, 400.0] {
        head.observe_episode_end(&EpisodeCost {
            cost,
            discounted_cost: 0.0,
            steps: 500,
        });
    }
    // The last two: Ĵc = 300, and one gradient step of β = 1 · 0.04 · (300 − 50).
    let mut replay = ReplayBuffer::new(4, 2, 1);
    let mut metrics = Metrics::new();
    head.after_update(&mut replay, |s: &Tensor| s.narrow(1, 0, 1), &mut metrics);
    let pushed: Vec<(String, f64)> = metrics.iter().map(|(n, v)| (n.to_string(), v)).collect();
    assert!(
        pushed.contains(&("constraint/jc_estimate".into(), 300.0)),
        "{pushed:?}"
    );
    assert!((head.beta() - 10.0).abs() < 1e-9, "β = {}", head.beta());
}

/// `jc_source: recent_episodes` under a discounted limit, as the episode-cost
/// presets (`saclag`, `sacpid`, `td3lag`) drive β: Ĵc is the mean over the
/// last `recent_episodes` finished training episodes of their cost returns
/// from the start, discounted at γ_c, accumulated step by step as the
/// trainer does (`EnvCursor::add_step`). By hand at γ_c = 0.5, with the
/// last two of three episodes kept:
/// - costs [4, 0, 2]: 4 + 0.5·0 + 0.25·2 = 4.5 (dropped: the oldest);
/// - costs [1, 2, 4, 8]: 1 + 1 + 1 + 1 = 4;
/// - costs [0, 6]: 0 + 3 = 3;
///
/// so Ĵc = (4 + 3)/2 = 3.5, on the limit's own scale (factor 1), and one
/// gradient step of β is 1 · (3.5 − 2) = 1.5.
#[test]
fn episode_costs_under_a_discounted_limit_are_the_mean_discounted_return_of_the_last_episodes() {
    let spec = spec(CostLimit::discounted(2.0, 0.5), 4);
    let mut head = head(
        &format!(
            "{{{SMALL}, jc_source: recent_episodes, recent_episodes: 2, jc_every: 1, \
             multiplier: {{type: lagrangian, lr: 1.0}}}}"
        ),
        &spec,
    )
    .unwrap();
    assert_eq!(head.measure().source, JcSource::RecentEpisodes);
    assert!(!head.measure().per_episode);
    assert_eq!(head.measure().multiplier_scale, 1.0);
    assert_eq!(head.limit(), 2.0, "the discounted limit itself");
    for costs in [&[4.0, 0.0, 2.0][..], &[1.0, 2.0, 4.0, 8.0], &[0.0, 6.0]] {
        let mut episode = aec_train::EnvCursor::new(0);
        episode.start_episode(vec![0.0, 0.0]);
        for &cost in costs {
            episode.add_step(1.0, cost, head.gamma());
        }
        head.observe_episode_end(&episode.episode_cost_so_far());
    }
    let mut replay = ReplayBuffer::new(4, 2, 1);
    let mut metrics = Metrics::new();
    head.after_update(&mut replay, |s: &Tensor| s.narrow(1, 0, 1), &mut metrics);
    assert_eq!(metrics.get("constraint/jc_estimate"), Some(3.5));
    assert!((head.beta() - 1.5).abs() < 1e-12, "β = {}", head.beta());
}

#[test]
fn a_discounted_limit_lends_its_discount_and_refuses_another() {
    let spec = spec(CostLimit::discounted(10.0, 0.99), 1000);
    let head = head(&format!("{{{SMALL}}}"), &spec).unwrap();
    assert_eq!(head.measure().source, JcSource::StartStates);
    assert_eq!(head.gamma(), 0.99, "γ_c defaults to the limit's");
    assert_eq!(head.limit(), 10.0);
    let err = self::head(&format!("{{{SMALL}, gamma: 0.95}}"), &spec)
        .unwrap_err()
        .to_string();
    assert!(err.contains("`agent.cost_critic.gamma`"), "{err}");
    assert!(err.contains("0.95") && err.contains("0.99"), "{err}");
}

#[test]
fn start_states_for_a_long_budget_spread_it_and_warn() {
    let spec = spec(CostLimit::per_episode(50.0), 500);
    let head = head(&format!("{{{SMALL}, jc_source: start_states}}"), &spec).unwrap();
    // 50 (1 − 0.95^500)/(0.05 · 500) = 2.0
    assert!((head.limit() - 2.0).abs() < 1e-9);
    assert_eq!(head.warnings().len(), 1);
    assert!(head.warnings()[0].contains("recent_episodes"));
}

#[test]
fn the_schedule_is_read_by_its_name_before_the_rename_too() {
    let old: ConstraintConfig =
        serde_yaml_ng::from_str("{multiplier_every: 7, multiplier_batch: 9}").unwrap();
    let new: ConstraintConfig = serde_yaml_ng::from_str("{jc_every: 7, jc_batch: 9}").unwrap();
    assert_eq!((old.jc_every, old.jc_batch), (7, 9));
    assert_eq!(
        serde_yaml_ng::to_string(&old).unwrap(),
        serde_yaml_ng::to_string(&new).unwrap(),
        "a config written with the old names resolves to the one written now"
    );
    let both = serde_yaml_ng::from_str::<ConstraintConfig>("{multiplier_every: 7, jc_every: 8}");
    assert!(both.is_err(), "both names at once are refused");
}
