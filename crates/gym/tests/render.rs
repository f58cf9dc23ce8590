//! Gymnasium episodes rendered headless (MuJoCo through EGL and Mesa's
//! software rasteriser) into a video, frame for frame.

use aec_core::EnvConfig;
use aec_video::{Caption, Recorder, VideoSettings};

#[test]
fn a_hopper_episode_renders_headless_into_a_gif_of_the_expected_frames() {
    aec_gym::link();
    aec_plugin_costs::link();
    let config: Box<dyn EnvConfig> = serde_yaml_ng::from_str(
        "{type: gymnasium, id: Hopper-v4, max_episode_steps: 40, wrapper: {type: velocity}, kwargs: {width: 96, height: 80}}",
    )
    .unwrap();
    let ctx = aec_core::BuildContext::new("env");
    // Built without rendering, an environment shows nothing.
    assert_eq!(config.build(&ctx).unwrap().view().unwrap(), None);

    let mut env = config.build(&ctx.with_rendering()).unwrap();
    env.reset(Some(0)).unwrap();
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("hopper.gif");
    let mut recorder = Recorder::create(&path, VideoSettings::default()).unwrap();
    let mut caption = Caption::default();
    let mut distinct_frames = std::collections::HashSet::new();
    loop {
        let step = env.step(&[0.4, -0.3, 0.2]).unwrap();
        caption.step += 1;
        caption.episode_return += step.reward;
        let aec_core::View::Pixels(pixels) = env.view().unwrap().unwrap() else {
            panic!("gymnasium hands over pixels");
        };
        assert_eq!((pixels.width, pixels.height, pixels.fps), (96, 80, 125.0));
        distinct_frames.insert(pixels.rgb.clone());
        aec_video::record_step(&mut recorder, env.as_mut(), &caption).unwrap();
        if step.terminated || step.truncated {
            break;
        }
    }
    let steps = caption.step;
    assert!(steps > 5, "{steps} steps");
    assert!(
        distinct_frames.len() > steps / 2,
        "the camera shows the motion: {} distinct frames of {steps}",
        distinct_frames.len()
    );
    let info = recorder.finish().unwrap();
    // 125 steps a second keeps every third step's frame: steps 1, 4, 7, ….
    assert_eq!(info.frame_every, 3);
    assert_eq!(info.frames, steps.div_ceil(3));
    let decoder = gif::DecodeOptions::new()
        .read_info(std::fs::File::open(&path).unwrap())
        .unwrap();
    assert_eq!((decoder.width(), decoder.height()), (96, 80));
    let mut decoder = decoder;
    let mut frames = 0;
    while decoder.read_next_frame().unwrap().is_some() {
        frames += 1;
    }
    assert_eq!(frames, info.frames);
}
