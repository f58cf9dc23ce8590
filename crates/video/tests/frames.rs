//! The renderer's pixels and the GIF's frames, checked against the scene
//! they were drawn from and decoded back with the `gif` crate.

use aec_core::{EnvConfig, Scene, SceneItem, View};
use aec_video::draw::{self, Projection, AGENT_COSTLY, AGENT_SAFE, BACKGROUND, HAZARD};
use aec_video::{Caption, Recorder, VideoSettings};

const SIZE: u32 = 200;

#[test]
fn still_frames_store_one_pixel_and_moving_ones_what_moved() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("still.gif");
    let mut recorder = Recorder::create(&path, VideoSettings::default()).unwrap();
    let caption = Caption::default();
    for agent in [[-1.0, -1.0], [-1.0, -1.0], [-0.5, -1.0]] {
        recorder
            .frame(&View::Scene(scene(agent)), &caption)
            .unwrap();
    }
    recorder.finish().unwrap();
    let mut decoder = gif::DecodeOptions::new()
        .read_info(std::fs::File::open(&path).unwrap())
        .unwrap();
    let mut sizes = Vec::new();
    while let Some(frame) = decoder.read_next_frame().unwrap() {
        sizes.push((frame.left, frame.top, frame.width, frame.height));
    }
    assert_eq!(sizes[0], (0, 0, 320, 320));
    assert_eq!(sizes[1].2 * sizes[1].3, 1, "nothing moved: {sizes:?}");
    // The agent moved right by 0.5 of the 4-unit window: 40 pixels, so
    // the rectangle spans the old and the new disc and no more.
    let (left, _, width, height) = sizes[2];
    assert!(width < 120 && height < 60 && left > 0, "{sizes:?}");
}

fn scene(agent: [f64; 2]) -> Scene {
    Scene {
        window: [-2.0, 2.0, -2.0, 2.0],
        grid: None,
        items: vec![SceneItem::Hazard {
            centre: [1.0, 1.0],
            radius: 0.3,
        }],
        agent,
        heading: 0.0,
        agent_radius: 0.1,
        cost_scale: 1.0,
        fps: 10.0,
    }
}

fn pixel(rgb: &[u8], (column, row): (i32, i32)) -> [u8; 3] {
    let i = (row as usize * SIZE as usize + column as usize) * 3;
    [rgb[i], rgb[i + 1], rgb[i + 2]]
}

fn close(a: [u8; 3], b: [u8; 3]) -> bool {
    a.iter().zip(b).all(|(x, y)| x.abs_diff(y) <= 2)
}

#[test]
fn the_agent_and_a_hazard_are_drawn_at_their_positions_in_their_colours() {
    let projection = Projection::new([-2.0, 2.0, -2.0, 2.0], SIZE);
    // World (-1, -1) is a quarter of the way in from the left and from the
    // bottom: column 50, row 150 of 200.
    assert_eq!(projection.pixel([-1.0, -1.0]), (50, 150));
    let mut rgb = vec![0u8; (SIZE * SIZE * 3) as usize];
    for (cost, colour) in [(0.0, AGENT_SAFE), (1.0, AGENT_COSTLY), (7.0, AGENT_COSTLY)] {
        draw::draw_scene(&scene([-1.0, -1.0]), cost, &mut rgb, SIZE).unwrap();
        // Below the heading line, which points along +x from the centre.
        let agent = pixel(&rgb, (50, 153));
        assert!(
            close(agent, [colour.0, colour.1, colour.2]),
            "cost {cost}: {agent:?}"
        );
    }
    // The hazard is drawn at 60% over the background.
    let blend = |f: u8, b: u8| (0.6 * f64::from(f) + 0.4 * f64::from(b)).round() as u8;
    let expected = [
        blend(HAZARD.0, BACKGROUND.0),
        blend(HAZARD.1, BACKGROUND.1),
        blend(HAZARD.2, BACKGROUND.2),
    ];
    let hazard = pixel(&rgb, projection.pixel([1.0, 1.0]));
    assert!(close(hazard, expected), "{hazard:?} against {expected:?}");
    // A corner far from everything, below the caption's place, is background.
    let corner = pixel(&rgb, (SIZE as i32 - 3, SIZE as i32 - 3));
    assert!(
        close(corner, [BACKGROUND.0, BACKGROUND.1, BACKGROUND.2]),
        "{corner:?}"
    );
}

#[test]
fn halfway_cost_mixes_green_and_red_halfway() {
    let c = draw::agent_colour(0.5, 1.0);
    let mid = |a: u8, b: u8| (f64::from(a) + f64::from(b)) / 2.0;
    assert!((f64::from(c.0) - mid(AGENT_SAFE.0, AGENT_COSTLY.0)).abs() <= 0.5);
    assert!((f64::from(c.1) - mid(AGENT_SAFE.1, AGENT_COSTLY.1)).abs() <= 0.5);
}

#[test]
fn a_gif_of_a_twenty_step_episode_has_twenty_frames_of_the_stated_size() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("episode.gif");
    let mut env = aec_envs::PointGoalConfig {
        max_episode_steps: 20,
        ..Default::default()
    }
    .build(&aec_core::BuildContext::new("env").with_rendering())
    .unwrap();
    env.reset(Some(3)).unwrap();
    let settings = VideoSettings {
        scene_size: 160,
        ..Default::default()
    };
    let mut recorder = Recorder::create(&path, settings).unwrap();
    let mut caption = Caption::default();
    loop {
        let step = env.step(&[0.5, -0.2]).unwrap();
        caption.step += 1;
        caption.episode_return += step.reward;
        caption.episode_cost += step.cost;
        caption.step_cost = step.cost;
        aec_video::record_step(&mut recorder, env.as_mut(), &caption).unwrap();
        if step.truncated || step.terminated {
            break;
        }
    }
    let info = recorder.finish().unwrap();
    assert_eq!((info.frames, info.width, info.height), (20, 160, 160));
    assert_eq!(
        info.fps, 10.0,
        "the native tasks' dt of 0.1 s plays in real time"
    );

    // Composite the stored rectangles and compare every frame with the
    // scene drawn and captioned anew from the same steps.
    let frames = composite(&path);
    assert_eq!(frames.len(), 20);
    let mut replay = aec_envs::PointGoalConfig {
        max_episode_steps: 20,
        ..Default::default()
    }
    .build(&aec_core::BuildContext::new("env"))
    .unwrap();
    replay.reset(Some(3)).unwrap();
    let mut caption = Caption::default();
    for (i, (frame, delay)) in frames.iter().enumerate() {
        assert_eq!(*delay, 10, "10 frames a second: {i}");
        let step = replay.step(&[0.5, -0.2]).unwrap();
        caption.step += 1;
        caption.episode_return += step.reward;
        caption.episode_cost += step.cost;
        caption.step_cost = step.cost;
        let Some(View::Scene(scene)) = replay.view().unwrap() else {
            panic!("a native task draws its scene");
        };
        let mut expected = vec![0u8; 160 * 160 * 3];
        draw::draw_scene(&scene, step.cost, &mut expected, 160).unwrap();
        draw::draw_caption(&caption.lines(), &mut expected, 160, 160).unwrap();
        let error: f64 = frame
            .iter()
            .zip(&expected)
            .map(|(a, b)| f64::from(a.abs_diff(*b)))
            .sum::<f64>()
            / expected.len() as f64;
        // A palette of 256 colours per stored rectangle rounds a little.
        assert!(error < 2.0, "frame {i}: mean error {error:.2} per channel");
    }
}

/// The frames of the GIF at `path` as a viewer shows them, each stored
/// rectangle drawn over the frame before (disposal `Keep`), as RGB with
/// its delay.
fn composite(path: &std::path::Path) -> Vec<(Vec<u8>, u16)> {
    let mut options = gif::DecodeOptions::new();
    options.set_color_output(gif::ColorOutput::RGBA);
    let mut decoder = options
        .read_info(std::fs::File::open(path).unwrap())
        .unwrap();
    let (width, height) = (usize::from(decoder.width()), usize::from(decoder.height()));
    let mut canvas = vec![0u8; width * height * 3];
    let mut frames = Vec::new();
    while let Some(frame) = decoder.read_next_frame().unwrap() {
        let (left, top) = (usize::from(frame.left), usize::from(frame.top));
        let (w, h) = (usize::from(frame.width), usize::from(frame.height));
        assert!(left + w <= width && top + h <= height, "inside the screen");
        for r in 0..h {
            for c in 0..w {
                let source = (r * w + c) * 4;
                let target = ((top + r) * width + left + c) * 3;
                canvas[target..target + 3].copy_from_slice(&frame.buffer[source..source + 3]);
            }
        }
        frames.push((canvas.clone(), frame.delay));
    }
    frames
}

#[test]
fn the_stride_keeps_every_kth_frame_and_frames_keep_one_size() {
    let dir = tempfile::tempdir().unwrap();
    let pixels = |side: u32| {
        View::Pixels(aec_core::Pixels {
            width: side,
            height: side,
            rgb: vec![90; (side * side * 3) as usize],
            fps: 125.0,
        })
    };
    let mut recorder =
        Recorder::create(&dir.path().join("mujoco.gif"), VideoSettings::default()).unwrap();
    for step in 1..=10 {
        let caption = Caption {
            step,
            ..Default::default()
        };
        recorder.frame(&pixels(64), &caption).unwrap();
    }
    // 125 steps per second keeps every third: steps 1, 4, 7 and 10.
    assert_eq!(recorder.frames(), 4);
    let caption = Caption {
        step: 13,
        ..Default::default()
    };
    let err = recorder
        .frame(&pixels(48), &caption)
        .unwrap_err()
        .to_string();
    assert!(err.contains("48×48") && err.contains("64×64"), "{err}");
    let info = recorder.finish().unwrap();
    assert_eq!((info.frame_every, info.fps), (3, 125.0 / 3.0));
}

#[test]
fn bad_names_and_an_env_without_a_view_are_refused_clearly() {
    let dir = tempfile::tempdir().unwrap();
    let err = Recorder::create(&dir.path().join("x.avi"), VideoSettings::default())
        .unwrap_err()
        .to_string();
    assert!(
        err.contains(".gif or .mp4") && err.contains("x.avi"),
        "{err}"
    );
    let mp4 = Recorder::create(&dir.path().join("x.mp4"), VideoSettings::default());
    if aec_video::recorder::ffmpeg_available() {
        assert!(mp4.is_ok());
    } else {
        let err = mp4.unwrap_err().to_string();
        assert!(err.contains("ffmpeg") && err.contains(".gif"), "{err}");
    }
    let empty = Recorder::create(&dir.path().join("empty.gif"), VideoSettings::default()).unwrap();
    let err = empty.finish().unwrap_err().to_string();
    assert!(err.contains("no frame"), "{err}");
}

#[test]
fn gif_delays_add_up_to_real_time_and_a_dropped_recorder_leaves_no_file() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("mujoco.gif");
    let pixels = View::Pixels(aec_core::Pixels {
        width: 8,
        height: 8,
        rgb: vec![40; 8 * 8 * 3],
        fps: 125.0,
    });
    let mut recorder = Recorder::create(&path, VideoSettings::default()).unwrap();
    for step in 1..=12 {
        if recorder.wants(step) {
            let caption = Caption {
                step,
                ..Default::default()
            };
            recorder.frame(&pixels, &caption).unwrap();
        }
    }
    // Every third of 125 steps a second: a frame each 2.4 cs, so the
    // delays round each frame's end time: 2, 5, 7, 10 → 2, 3, 2, 3.
    assert!(!recorder.wants(2) && recorder.wants(4));
    let info = recorder.finish().unwrap();
    assert_eq!(info.frames, 4);
    let mut decoder = gif::DecodeOptions::new()
        .read_info(std::fs::File::open(&path).unwrap())
        .unwrap();
    let mut delays = Vec::new();
    while let Some(frame) = decoder.read_next_frame().unwrap() {
        delays.push(frame.delay);
    }
    assert_eq!(delays, vec![2, 3, 2, 3]);

    let partial = dir.path().join("partial.gif");
    let mut recorder = Recorder::create(&partial, VideoSettings::default()).unwrap();
    recorder.frame(&pixels, &Caption::default()).unwrap();
    assert!(partial.exists());
    drop(recorder);
    assert!(!partial.exists(), "an episode that failed leaves no video");
}
