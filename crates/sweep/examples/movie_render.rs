//! Render time of `sweep movie` on one core, apart from the replay (BENCHMARKS.md, "Movie").
//!
//! Replays a job once, keeps its frames in memory, then times drawing and encoding them:
//! the fixed-palette GIF that `sweep movie` writes, and the alternative considered, a GIF
//! whose every frame is quantised from RGB by NeuQuant (`gif::Frame::from_rgb_speed`, what
//! a full-colour rasteriser such as plotters' bitmap backend would need). Optionally writes
//! one frame as a PNG to look at.
//!
//! ```sh
//! sweep single --profile log --u-star 4 --seed 1 --t-end 40 --set collision.t_c=1e-5 --out std.h5
//! cargo run --release -p sweep --example movie_render -- std.h5 [--png frame.png]
//! ```

use std::path::PathBuf;
use std::time::Instant;
use sweep::movie::render::{ColorMode, FrameData, Layout, Renderer, PALETTE};
use sweep::movie::{gif::GifWriter, replay};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let job_path = PathBuf::from(args.first().ok_or("usage: movie_render JOB.h5 [--png F]")?);
    let png = args
        .iter()
        .position(|a| a == "--png")
        .and_then(|i| args.get(i + 1));
    let job = replay::load(&job_path)?;
    let sched = replay::schedule(&job, Some(10.0), Some(39.9), None)?;
    let t0 = Instant::now();
    let mut frames: Vec<FrameData> = Vec::new();
    let check = replay::run(&job, sched, |f| {
        frames.push(f.clone());
        Ok(())
    })?;
    let replay_s = t0.elapsed().as_secs_f64();
    let s = &job.scenario;
    let layout = Layout::new(s.domain.width, s.domain.height);
    let radii: Vec<f64> = frames[0].grains.iter().map(|g| g.radius).collect();
    println!(
        "{} frames of {} grains ({} × {} box), replay {replay_s:.2} s, q bit-identical at {}/{}",
        frames.len(),
        radii.len(),
        s.domain.width,
        s.domain.height,
        check.identical,
        check.frames
    );
    let out = std::env::temp_dir().join(format!("movie-render-{}.gif", std::process::id()));

    for mode in [ColorMode::Size, ColorMode::Speed] {
        let mut r = Renderer::new(layout, mode, s, &radii);
        let (w, h) = r.size();
        let t0 = Instant::now();
        let mut draw = 0.0;
        let mut gif = GifWriter::create(&out, w, h, 10)?;
        for f in &frames {
            let td = Instant::now();
            let px = r.render(f);
            draw += td.elapsed().as_secs_f64();
            gif.frame(px)?;
        }
        gif.finish()?;
        let total = t0.elapsed().as_secs_f64();
        let bytes = std::fs::metadata(&out)?.len();
        println!(
            "fixed palette, --color {:5}: {} frames {w}×{h} in {total:.3} s ({:.2} ms/frame; drawing {draw:.3} s, LZW + write {:.3} s), {:.2} MB",
            mode.name(),
            frames.len(),
            1e3 * total / frames.len() as f64,
            total - draw,
            bytes as f64 / 1e6
        );
    }

    // The alternative: RGB frames quantised one by one (NeuQuant, speed 10 = gif's default
    // trade-off). Timed on the first 30 frames: it is the slow one.
    let n_alt = frames.len().min(30);
    let mut r = Renderer::new(layout, ColorMode::Size, s, &radii);
    let (w, h) = r.size();
    let file = std::io::BufWriter::new(std::fs::File::create(&out)?);
    let mut enc = gif::Encoder::new(file, w as u16, h as u16, &[])?;
    let t0 = Instant::now();
    for f in &frames[..n_alt] {
        let rgb: Vec<u8> = r
            .render(f)
            .iter()
            .flat_map(|&i| PALETTE[i as usize])
            .collect();
        let mut frame = gif::Frame::from_rgb_speed(w as u16, h as u16, &rgb, 10);
        frame.delay = 10;
        enc.write_frame(&frame)?;
    }
    drop(enc);
    let alt = t0.elapsed().as_secs_f64();
    println!(
        "alternative, NeuQuant per frame (speed 10): {n_alt} frames in {alt:.3} s ({:.1} ms/frame; {:.1} s for {} frames)",
        1e3 * alt / n_alt as f64,
        alt / n_alt as f64 * frames.len() as f64,
        frames.len()
    );
    let _ = std::fs::remove_file(&out);

    if let Some(p) = png {
        let f = &frames[frames.len() / 2];
        let mode = if f.grains[0].class.is_some() {
            ColorMode::Regime
        } else {
            ColorMode::Size
        };
        let mut r = Renderer::new(layout, mode, s, &radii);
        let rgb: Vec<u8> = r
            .render(f)
            .iter()
            .flat_map(|&i| PALETTE[i as usize])
            .collect();
        image::save_buffer(p, &rgb, w as u32, h as u32, image::ColorType::Rgb8)?;
        println!("wrote frame t = {} to {p}", f.t);
    }
    Ok(())
}
