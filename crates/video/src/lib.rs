//! Episode videos.
//!
//! - [`draw`]: a native task's [`aec_core::Scene`] drawn into pixels with
//!   plotters (arena, walls, hazards, goal, track, the agent coloured by the
//!   step's cost with a heading line), and the caption written over any
//!   frame.
//! - [`recorder`]: frames of [`aec_core::View`]s captioned with the step,
//!   return and cost so far, written as GIF (the `gif` crate) or MP4 (an
//!   `ffmpeg` child fed raw RGB).
//! - [`font`]: the font every picture of the toolkit writes with.
//!
//! [`record_step`] is what an episode loop calls after each step.
#![warn(missing_docs)]

pub mod draw;
pub mod font;
pub mod recorder;

pub use recorder::{Caption, Format, Recorder, VideoInfo, VideoSettings};

use aec_core::{Env, Error, Result};

/// Adds the frame of `env`'s state after the step `caption` describes (the
/// environment renders only the steps the stride keeps); an error when the
/// environment shows nothing, so that a video is never silently empty.
pub fn record_step(recorder: &mut Recorder, env: &mut dyn Env, caption: &Caption) -> Result<()> {
    if !recorder.wants(caption.step) {
        return Ok(());
    }
    let view = env.view()?.ok_or_else(|| {
        Error::Video(
            "this environment shows no view to record; the native tasks draw their \
             scene, and gymnasium environments render with render_mode=\"rgb_array\""
                .into(),
        )
    })?;
    recorder.frame(&view, caption)
}
