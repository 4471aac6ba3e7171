//! The checkpoint file of a running job (`<id>.ckpt.json`): its header (which job, which
//! parameters and start, how far, how long) and the engine's `Checkpoint`, under a SHA-256
//! of their exact bytes.
//!
//! On disk: `{"content_sha256": "<hex>", "body": {<header>, "checkpoint": {...}}}`. The
//! digest covers the bytes of `body` as written (serde_json's raw values keep them), so a
//! flipped digit in a position or a clock is found before the engine is handed the state.
//! A file of the earlier format (the body alone, no digest) still reads: checkpoints of a
//! sweep interrupted under an older binary keep resuming. Owns only the format; what to
//! do with a rejected file is the caller's.

use crate::define::canonical::sha256_hex;
use sediment_core::Checkpoint;
use serde::{Deserialize, Serialize};
use serde_json::value::RawValue;

/// A job's checkpoint: header and engine state.
#[derive(Serialize, Deserialize)]
pub struct CheckpointFile {
    /// The job's id.
    pub job_id: String,
    /// sha256 of the job's scenario: a checkpoint of other parameters is never resumed.
    pub params_hash: String,
    /// Digest of the bed the run started from; absent for a fresh start.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub start: Option<String>,
    /// Simulated time reached (t0).
    pub sim_time: f64,
    /// The run's `t_end` (t0).
    pub t_end: f64,
    /// Wall seconds spent on the job so far, every session included.
    pub wall_seconds: f64,
    /// The engine's state.
    pub checkpoint: Checkpoint,
}

/// The header alone (what `sweep status` shows), read without the engine state.
#[derive(Deserialize)]
pub struct CheckpointHead {
    /// See [`CheckpointFile::params_hash`].
    #[serde(default)]
    pub params_hash: String,
    /// See [`CheckpointFile::sim_time`].
    pub sim_time: f64,
    /// See [`CheckpointFile::t_end`].
    pub t_end: f64,
    /// See [`CheckpointFile::wall_seconds`].
    #[serde(default)]
    pub wall_seconds: f64,
}

#[derive(Serialize)]
struct Envelope<'a> {
    content_sha256: String,
    body: &'a RawValue,
}

#[derive(Deserialize)]
struct EnvelopeIn<'a> {
    content_sha256: String,
    #[serde(borrow)]
    body: &'a RawValue,
}

/// The bytes to write for `file`.
pub fn encode(file: &CheckpointFile) -> Vec<u8> {
    let body = serde_json::to_string(file).expect("a checkpoint serialises");
    let raw = RawValue::from_string(body).expect("serde_json writes valid JSON");
    let envelope = Envelope {
        content_sha256: sha256_hex(raw.get()),
        body: &raw,
    };
    serde_json::to_vec(&envelope).expect("an envelope serialises")
}

/// The whole checkpoint, after checking its digest; `Err` says why it cannot be trusted.
pub fn decode(bytes: &[u8]) -> Result<CheckpointFile, String> {
    parse(verified_body(bytes)?)
}

/// The header alone, after checking the digest.
pub fn decode_head(bytes: &[u8]) -> Result<CheckpointHead, String> {
    parse(verified_body(bytes)?)
}

fn parse<'a, T: Deserialize<'a>>(body: &'a str) -> Result<T, String> {
    serde_json::from_str(body).map_err(|e| format!("not a checkpoint ({e})"))
}

/// The body's text: checked against the digest, or the whole file for the earlier format.
fn verified_body(bytes: &[u8]) -> Result<&str, String> {
    let text = std::str::from_utf8(bytes)
        .map_err(|e| format!("not text (byte {} is not UTF-8)", e.valid_up_to()))?;
    match serde_json::from_str::<EnvelopeIn>(text) {
        Ok(env) if sha256_hex(env.body.get()) == env.content_sha256 => Ok(env.body.get()),
        Ok(env) => Err(crate::store::digest::mismatch(
            &env.content_sha256,
            &sha256_hex(env.body.get()),
        )),
        Err(_) if !text.contains("\"content_sha256\"") => Ok(text),
        Err(e) => Err(format!("not a checkpoint ({e})")),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn file() -> CheckpointFile {
        let sim = sediment_core::Simulation::new(&sediment_core::stress::small_bed(1.0)).unwrap();
        CheckpointFile {
            job_id: "0123456789abcdef".into(),
            params_hash: "abc".into(),
            start: None,
            sim_time: sim.time(),
            t_end: 1.0,
            wall_seconds: 0.25,
            checkpoint: sim.checkpoint(),
        }
    }

    #[test]
    fn an_encoded_checkpoint_decodes_to_the_same_bytes() {
        let f = file();
        let bytes = encode(&f);
        let back = decode(&bytes).unwrap();
        assert_eq!(encode(&back), bytes);
        assert_eq!(decode_head(&bytes).unwrap().wall_seconds, 0.25);
    }

    #[test]
    fn a_changed_digit_anywhere_in_the_body_is_refused() {
        let bytes = encode(&file());
        let text = String::from_utf8(bytes).unwrap();
        let body_at = text.find("\"body\"").unwrap();
        // Every digit of the body, changed one at a time (a sample of them, spread out).
        let digits: Vec<usize> = text[body_at..]
            .char_indices()
            .filter(|(_, c)| c.is_ascii_digit())
            .map(|(i, _)| body_at + i)
            .collect();
        for &i in digits.iter().step_by(digits.len() / 50 + 1) {
            let mut b = text.clone().into_bytes();
            b[i] = if b[i] == b'7' { b'3' } else { b'7' };
            let e = decode(&b)
                .err()
                .unwrap_or_else(|| panic!("byte {i} accepted"));
            assert!(e.starts_with("checksum mismatch"), "{e}");
            assert!(!e.contains('\n'));
        }
    }

    #[test]
    fn garbage_and_the_earlier_format_are_told_apart() {
        let e = decode(&[0xff, 0x00, 0x13, 0x37]).err().unwrap();
        assert!(e.starts_with("not text"), "{e}");
        let e = decode(b"{\"hello\": 1}").err().unwrap();
        assert!(e.starts_with("not a checkpoint"), "{e}");
        let legacy = serde_json::to_vec(&file()).unwrap();
        assert_eq!(decode(&legacy).unwrap().params_hash, "abc");
    }
}
