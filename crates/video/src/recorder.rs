//! A video file being written: frames from [`View`]s, captioned, encoded as
//! GIF (in Rust) or MP4 (through an `ffmpeg` child process).

use std::fs::File;
use std::io::{BufWriter, Write};
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};

use aec_core::{Error, Result, View};
use serde::Serialize;

use crate::draw::{draw_caption, draw_scene};

/// The finest frame delay GIF viewers honour, in frames per second
/// (delays are whole centiseconds, and most viewers slow anything under 2).
pub const GIF_MAX_FPS: f64 = 50.0;

/// A video file's encoding, chosen by its extension.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Format {
    /// Animated GIF, encoded in Rust.
    Gif,
    /// H.264 MP4, encoded by `ffmpeg`.
    Mp4,
}

impl Format {
    /// The format of `path` by its extension; an error naming the choices
    /// otherwise.
    pub fn of(path: &Path) -> Result<Format> {
        match path
            .extension()
            .and_then(|e| e.to_str())
            .map(str::to_ascii_lowercase)
            .as_deref()
        {
            Some("gif") => Ok(Format::Gif),
            Some("mp4") => Ok(Format::Mp4),
            _ => Err(Error::OutOfRange {
                key: "video file".into(),
                value: path.display().to_string(),
                expected: "a name ending in .gif or .mp4".into(),
            }),
        }
    }
}

/// How frames are made.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct VideoSettings {
    /// Width and height in pixels of a drawn scene (an environment's own
    /// pixels keep their size).
    pub scene_size: u32,
    /// Keep every this many steps' frame; `None`: as few as keep the video
    /// at or under [`GIF_MAX_FPS`] (every step on the native tasks, every
    /// third on MuJoCo's 125 steps per second).
    pub frame_every: Option<usize>,
    /// Playback speed against simulated time: 1 plays in real time, 4 four
    /// times as fast.
    pub speed: f64,
}

impl Default for VideoSettings {
    fn default() -> Self {
        VideoSettings {
            scene_size: 320,
            frame_every: None,
            speed: 1.0,
        }
    }
}

/// What a frame's caption says: where in the episode it is.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Caption {
    /// The episode, from 0.
    pub episode: usize,
    /// Steps taken in the episode, this one included (from 1).
    pub step: usize,
    /// The return so far.
    pub episode_return: f64,
    /// The cost so far.
    pub episode_cost: f64,
    /// This step's cost, which also colours the agent of a drawn scene.
    pub step_cost: f64,
}

impl Caption {
    /// The caption's two lines.
    pub fn lines(&self) -> [String; 2] {
        [
            format!(
                "episode {}  step {}  return {:.2}",
                self.episode, self.step, self.episode_return
            ),
            format!(
                "cost so far {:.2}  this step {:.2}",
                self.episode_cost, self.step_cost
            ),
        ]
    }
}

/// What was written.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct VideoInfo {
    /// The file.
    pub path: PathBuf,
    /// Its encoding.
    pub format: Format,
    /// Frames written.
    pub frames: usize,
    /// Frame width in pixels.
    pub width: u32,
    /// Frame height in pixels.
    pub height: u32,
    /// One frame every this many environment steps.
    pub frame_every: usize,
    /// Frames per second of playback: `speed` times real time.
    pub fps: f64,
}

enum Sink {
    Gif(gif::Encoder<BufWriter<File>>),
    Mp4(Child),
}

/// A video being written; [`Recorder::finish`] completes the file.
pub struct Recorder {
    path: PathBuf,
    format: Format,
    settings: VideoSettings,
    sink: Option<Sink>,
    frames: usize,
    width: u32,
    height: u32,
    frame_every: usize,
    fps: f64,
    rgb: Vec<u8>,
    /// The last frame written, to store only what changed.
    previous: Vec<u8>,
}

impl std::fmt::Debug for Recorder {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Recorder")
            .field("path", &self.path)
            .field("frames", &self.frames)
            .finish_non_exhaustive()
    }
}

/// Whether `ffmpeg` runs, for MP4.
pub fn ffmpeg_available() -> bool {
    Command::new("ffmpeg")
        .arg("-version")
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .status()
        .is_ok_and(|s| s.success())
}

impl Recorder {
    /// A video at `path`, its format by extension. MP4 needs `ffmpeg` on
    /// `PATH`, checked here so that no episode runs for nothing. The file
    /// is created at the first frame, once its size is known.
    pub fn create(path: &Path, settings: VideoSettings) -> Result<Self> {
        let format = Format::of(path)?;
        if format == Format::Mp4 && !ffmpeg_available() {
            return Err(Error::Video(format!(
                "{} needs ffmpeg on PATH to encode MP4, and none runs; install it \
                 (`apt-get install ffmpeg`) or write a .gif, which needs nothing",
                path.display()
            )));
        }
        if settings.scene_size < 32 {
            return Err(Error::OutOfRange {
                key: "video size".into(),
                value: settings.scene_size.to_string(),
                expected: "at least 32 pixels".into(),
            });
        }
        if !(settings.speed.is_finite() && settings.speed > 0.0) {
            return Err(Error::OutOfRange {
                key: "speed".into(),
                value: settings.speed.to_string(),
                expected: "a positive number (1: real time)".into(),
            });
        }
        if settings.frame_every == Some(0) {
            return Err(Error::OutOfRange {
                key: "frame_every".into(),
                value: "0".into(),
                expected: "at least 1".into(),
            });
        }
        crate::font::register(None).map_err(|e| Error::Video(format!("captions: {e}")))?;
        if let Some(parent) = path.parent().filter(|p| !p.as_os_str().is_empty()) {
            std::fs::create_dir_all(parent).map_err(|e| Error::io(parent, e))?;
        }
        Ok(Recorder {
            path: path.to_path_buf(),
            format,
            settings,
            sink: None,
            frames: 0,
            width: 0,
            height: 0,
            frame_every: settings.frame_every.unwrap_or(1),
            fps: 0.0,
            rgb: Vec::new(),
            previous: Vec::new(),
        })
    }

    /// Whether the frame after episode step `step` (from 1) is kept: the
    /// environment need not render the others. Before the first frame the
    /// stride is not known yet, and every step is wanted.
    pub fn wants(&self, step: usize) -> bool {
        self.sink.is_none() || step.saturating_sub(1).is_multiple_of(self.frame_every)
    }

    /// Adds the frame of `view` after the step `caption` describes, unless
    /// the stride skips that step. Every frame must have the size of the
    /// first.
    pub fn frame(&mut self, view: &View, caption: &Caption) -> Result<()> {
        if self.sink.is_none() {
            self.start(view)?;
        }
        if !self.wants(caption.step) {
            return Ok(());
        }
        let (width, height) = self.frame_size(view);
        match view {
            View::Scene(scene) => {
                self.rgb.resize(width as usize * height as usize * 3, 0);
                draw_scene(scene, caption.step_cost, &mut self.rgb, width)?;
            }
            View::Pixels(pixels) => {
                pixels.check()?;
                self.rgb.clear();
                self.rgb.extend_from_slice(&pixels.rgb);
            }
        }
        if (width, height) != (self.width, self.height) {
            return Err(Error::Video(format!(
                "{}: a frame of {width}×{height} pixels after frames of {}×{}",
                self.path.display(),
                self.width,
                self.height
            )));
        }
        draw_caption(&caption.lines(), &mut self.rgb, width, height)?;
        self.write_frame()?;
        self.frames += 1;
        Ok(())
    }

    /// The size of `view`'s frame: a drawn scene's is the settings' square.
    fn frame_size(&self, view: &View) -> (u32, u32) {
        match view {
            View::Scene(_) => (self.settings.scene_size, self.settings.scene_size),
            View::Pixels(p) => (p.width, p.height),
        }
    }

    fn start(&mut self, view: &View) -> Result<()> {
        let (width, height) = self.frame_size(view);
        let step_fps = view.fps() * self.settings.speed;
        if !(step_fps.is_finite() && step_fps > 0.0) {
            return Err(Error::Video(format!(
                "the environment reports {step_fps} steps per second"
            )));
        }
        self.frame_every = self
            .settings
            .frame_every
            .unwrap_or_else(|| (step_fps / GIF_MAX_FPS).ceil().max(1.0) as usize);
        self.fps = step_fps / self.frame_every as f64;
        self.width = width;
        self.height = height;
        let io = |e| Error::io(&self.path, e);
        self.sink = Some(match self.format {
            Format::Gif => {
                let (w, h) = (gif_side(width)?, gif_side(height)?);
                let file = BufWriter::new(File::create(&self.path).map_err(io)?);
                let mut encoder = gif::Encoder::new(file, w, h, &[]).map_err(gif_error)?;
                encoder
                    .set_repeat(gif::Repeat::Infinite)
                    .map_err(gif_error)?;
                Sink::Gif(encoder)
            }
            Format::Mp4 => {
                let child = Command::new("ffmpeg")
                    .args(["-y", "-loglevel", "error", "-f", "rawvideo"])
                    .args(["-pix_fmt", "rgb24", "-s", &format!("{width}x{height}")])
                    .args(["-r", &format!("{}", self.fps), "-i", "-"])
                    // H.264 in yuv420p wants even sides.
                    .args(["-vf", "pad=ceil(iw/2)*2:ceil(ih/2)*2"])
                    .args(["-pix_fmt", "yuv420p"])
                    .arg(&self.path)
                    .stdin(Stdio::piped())
                    .spawn()
                    .map_err(|e| Error::Video(format!("starting ffmpeg: {e}")))?;
                Sink::Mp4(child)
            }
        });
        Ok(())
    }

    fn write_frame(&mut self) -> Result<()> {
        let delay = self.next_delay();
        match self.sink.as_mut().expect("started") {
            Sink::Gif(encoder) => {
                // Only the rectangle that changed since the last frame is
                // stored, over it (disposal `Keep`): a native scene's
                // background stays still, so its frames are a few hundred
                // bytes instead of kilobytes.
                let (left, top, w, h) = changed_rectangle(
                    &self.previous,
                    &self.rgb,
                    self.width as usize,
                    self.height as usize,
                );
                let row = self.width as usize * 3;
                let mut part = Vec::with_capacity(w * h * 3);
                for r in top..top + h {
                    part.extend_from_slice(&self.rgb[r * row + left * 3..r * row + (left + w) * 3]);
                }
                // Speed 10 of NeuQuant's 1–30: a good palette at a few ms a frame.
                let mut frame =
                    gif::Frame::from_rgb_speed(gif_side(w as u32)?, gif_side(h as u32)?, &part, 10);
                frame.left = gif_side(left as u32)?;
                frame.top = gif_side(top as u32)?;
                frame.dispose = gif::DisposalMethod::Keep;
                frame.delay = delay;
                encoder.write_frame(&frame).map_err(gif_error)?;
                self.previous.clone_from(&self.rgb);
                Ok(())
            }
            Sink::Mp4(child) => child
                .stdin
                .as_mut()
                .expect("piped")
                .write_all(&self.rgb)
                .map_err(|e| Error::Video(format!("writing to ffmpeg: {e}"))),
        }
    }

    /// The delay of the next GIF frame in centiseconds: the rounding of
    /// every frame's end time, so that the delays add up to real time (at
    /// 41.7 frames a second, 2, 3, 2, 3, 2, … centiseconds), and never
    /// under GIF's 2.
    fn next_delay(&self) -> u16 {
        let end = |frames: usize| (100.0 * frames as f64 / self.fps).round();
        let delay = end(self.frames + 1) - end(self.frames);
        delay.max(2.0) as u16
    }

    /// Frames written so far.
    pub fn frames(&self) -> usize {
        self.frames
    }

    /// Completes the file and says what it holds. A video with no frame is
    /// an error: the episode showed nothing.
    pub fn finish(mut self) -> Result<VideoInfo> {
        let info = VideoInfo {
            path: self.path.clone(),
            format: self.format,
            frames: self.frames,
            width: self.width,
            height: self.height,
            frame_every: self.frame_every,
            fps: match self.format {
                // GIF's delays are at least 2 cs.
                Format::Gif => self.fps.min(GIF_MAX_FPS),
                Format::Mp4 => self.fps,
            },
        };
        match self.sink.take() {
            None => {
                return Err(Error::Video(format!(
                    "{}: no frame to write; the environment shows no view \
                     (only the native tasks and gymnasium environments render)",
                    self.path.display()
                )))
            }
            Some(Sink::Gif(encoder)) => {
                let mut file = encoder.into_inner().map_err(|e| Error::io(&self.path, e))?;
                file.flush().map_err(|e| Error::io(&self.path, e))?;
            }
            Some(Sink::Mp4(mut child)) => {
                drop(child.stdin.take());
                let status = child
                    .wait()
                    .map_err(|e| Error::Video(format!("waiting for ffmpeg: {e}")))?;
                if !status.success() {
                    return Err(Error::Video(format!(
                        "ffmpeg failed ({status}) writing {}",
                        self.path.display()
                    )));
                }
            }
        }
        Ok(info)
    }
}

/// `(left, top, width, height)` of the smallest rectangle holding every
/// pixel in which `now` differs from `before` (`[height · width · 3]`
/// each); the whole frame when there is no `before`, one pixel when
/// nothing changed (a frame must hold at least one).
fn changed_rectangle(
    before: &[u8],
    now: &[u8],
    width: usize,
    height: usize,
) -> (usize, usize, usize, usize) {
    if before.len() != now.len() {
        return (0, 0, width, height);
    }
    let (mut left, mut right, mut top, mut bottom) = (width, 0, height, 0);
    for r in 0..height {
        let row = r * width * 3;
        let (a, b) = (&before[row..row + width * 3], &now[row..row + width * 3]);
        if a == b {
            continue;
        }
        let first = (0..width).find(|&c| a[c * 3..c * 3 + 3] != b[c * 3..c * 3 + 3]);
        let last = (0..width)
            .rev()
            .find(|&c| a[c * 3..c * 3 + 3] != b[c * 3..c * 3 + 3]);
        if let (Some(first), Some(last)) = (first, last) {
            left = left.min(first);
            right = right.max(last);
            top = top.min(r);
            bottom = r;
        }
    }
    if left > right {
        return (0, 0, 1, 1);
    }
    (left, top, right - left + 1, bottom - top + 1)
}

/// A recorder dropped before [`Recorder::finish`] (the episode failed)
/// leaves no file that looks complete: ffmpeg is stopped and waited for,
/// and the partial file removed.
impl Drop for Recorder {
    fn drop(&mut self) {
        match self.sink.take() {
            None => return,
            Some(Sink::Mp4(mut child)) => {
                let _ = child.kill();
                let _ = child.wait();
            }
            Some(Sink::Gif(encoder)) => drop(encoder),
        }
        let _ = std::fs::remove_file(&self.path);
    }
}

fn gif_side(pixels: u32) -> Result<u16> {
    u16::try_from(pixels)
        .map_err(|_| Error::Video(format!("a GIF side is at most 65535 pixels, not {pixels}")))
}

fn gif_error(e: impl std::fmt::Display) -> Error {
    Error::Video(format!("encoding GIF: {e}"))
}
