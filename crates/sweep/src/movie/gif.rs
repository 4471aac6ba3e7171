//! The animated GIF: indexed frames on the fixed palette of [`super::render`], LZW-coded by
//! the pure-Rust `gif` crate, looping forever.
//!
//! Owns the frame delay (GIF counts in hundredths of a second) and the file's header; the
//! pixels come from [`super::render::Renderer`]. Writes to whatever path it is given: the
//! atomic rename is [`super::run`]'s.

use super::render::palette_bytes;
use std::borrow::Cow;
use std::fs::File;
use std::io::{self, BufWriter};
use std::path::Path;

/// Frame delay (hundredths of a second) for `fps` frames per second: GIF cannot say
/// better than 1/100 s, so 30 fps plays at 100/3.
pub fn delay_for_fps(fps: u32) -> u16 {
    ((100.0 / fps.max(1) as f64).round() as u16).max(1)
}

/// A whole looping GIF in memory from frames of palette indices (`width × height` each).
///
/// With `unused` (a palette index no frame uses), every frame after the first stores only
/// the pixels that changed, the others as that index made transparent over the frame
/// before: a bed at rest or a still background then costs almost nothing (measured on the
/// quick sweep's clips: about 3 times smaller).
pub fn encode(
    width: usize,
    height: usize,
    fps: u32,
    frames: &[Vec<u8>],
    unused: Option<u8>,
) -> io::Result<Vec<u8>> {
    let (w, h) = (
        u16::try_from(width).map_err(io::Error::other)?,
        u16::try_from(height).map_err(io::Error::other)?,
    );
    let mut out = Vec::new();
    {
        let mut encoder = gif::Encoder::new(&mut out, w, h, &palette_bytes()).map_err(to_io)?;
        encoder.set_repeat(gif::Repeat::Infinite).map_err(to_io)?;
        let mut previous: Option<&Vec<u8>> = None;
        for indices in frames {
            let delta: Option<Vec<u8>> = match (unused, previous) {
                (Some(t), Some(prev)) => Some(
                    indices
                        .iter()
                        .zip(prev)
                        .map(|(&now, &before)| if now == before { t } else { now })
                        .collect(),
                ),
                _ => None,
            };
            let frame = gif::Frame {
                width: w,
                height: h,
                delay: delay_for_fps(fps),
                dispose: gif::DisposalMethod::Keep,
                transparent: delta.as_ref().and(unused),
                buffer: match &delta {
                    Some(d) => Cow::Borrowed(d.as_slice()),
                    None => Cow::Borrowed(indices.as_slice()),
                },
                ..gif::Frame::default()
            };
            encoder.write_frame(&frame).map_err(to_io)?;
            previous = Some(indices);
        }
    }
    Ok(out)
}

/// An animated GIF being written.
pub struct GifWriter {
    encoder: gif::Encoder<BufWriter<File>>,
    width: u16,
    height: u16,
    delay: u16,
    frames: usize,
}

fn to_io(e: gif::EncodingError) -> io::Error {
    match e {
        gif::EncodingError::Io(e) => e,
        other => io::Error::other(other.to_string()),
    }
}

impl GifWriter {
    /// Creates `path` for frames of `width × height` pixels at `fps`.
    pub fn create(path: &Path, width: usize, height: usize, fps: u32) -> io::Result<Self> {
        let (w, h) = (
            u16::try_from(width).map_err(io::Error::other)?,
            u16::try_from(height).map_err(io::Error::other)?,
        );
        let file = BufWriter::new(File::create(path)?);
        let mut encoder = gif::Encoder::new(file, w, h, &palette_bytes()).map_err(to_io)?;
        encoder.set_repeat(gif::Repeat::Infinite).map_err(to_io)?;
        Ok(GifWriter {
            encoder,
            width: w,
            height: h,
            delay: delay_for_fps(fps),
            frames: 0,
        })
    }

    /// Appends one frame of palette indices (row-major, `width × height`).
    pub fn frame(&mut self, indices: &[u8]) -> io::Result<()> {
        let frame = gif::Frame {
            width: self.width,
            height: self.height,
            delay: self.delay,
            buffer: Cow::Borrowed(indices),
            ..gif::Frame::default()
        };
        self.encoder.write_frame(&frame).map_err(to_io)?;
        self.frames += 1;
        Ok(())
    }

    /// Frames written so far.
    pub fn frames(&self) -> usize {
        self.frames
    }

    /// Writes the trailer and flushes the file.
    pub fn finish(self) -> io::Result<()> {
        use std::io::Write;
        let mut w = self.encoder.into_inner()?;
        w.flush()?;
        w.into_inner().map_err(|e| e.into_error())?.sync_all()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_delta_encoded_gif_decodes_to_the_frames_drawn() {
        let (w, h) = (8, 4);
        let first: Vec<u8> = (0..w * h).map(|k| (k % 5) as u8).collect();
        let mut second = first.clone();
        second[3] = 9;
        second[17] = 2;
        let frames = vec![first, second];
        let bytes = encode(w, h, 10, &frames, Some(31)).unwrap();
        let mut opts = gif::DecodeOptions::new();
        opts.set_color_output(gif::ColorOutput::Indexed);
        let mut d = opts.read_info(bytes.as_slice()).unwrap();
        let mut canvas = vec![0u8; w * h];
        for (k, want) in frames.iter().enumerate() {
            let f = d.read_next_frame().unwrap().unwrap();
            for (c, &p) in canvas.iter_mut().zip(f.buffer.iter()) {
                if Some(p) != f.transparent {
                    *c = p;
                }
            }
            assert_eq!(&canvas, want, "frame {k}");
        }
        assert!(d.read_next_frame().unwrap().is_none());
    }

    #[test]
    fn delays_round_to_hundredths() {
        assert_eq!(delay_for_fps(10), 10);
        assert_eq!(delay_for_fps(30), 3);
        assert_eq!(delay_for_fps(200), 1);
        assert_eq!(delay_for_fps(1), 100);
    }
}
