//! Objects of `movies.h5`: the movie clips a report shows, copied from the job files
//! at aggregation so that a committed results directory (no job files) keeps them.

use super::{job, req, GroupSchema, Kind::*, Object};

/// A job file's optional frames object, required in a clip.
const fn required(o: Object) -> Object {
    Object {
        required: true,
        ..o
    }
}

/// The parent of every clip group.
pub const CLIPS_PARENT: &str = "movie";
/// Ensemble label of the clip.
pub const ENSEMBLE: Object = req("ensemble", Str);
/// Its shear velocity.
pub const U_STAR: Object = req("u_star", F64);
/// Why this u* was chosen (`lowest moving u*`, `saltation onset`, `largest u*`).
pub const REASON: Object = req("reason", Str);
/// The job the frames are from.
pub const JOB_ID: Object = req("job_id", Str);
/// Its replica index (the summary's `flux_q_first` is that run's q(t) when it is the
/// lowest).
pub const SEED_INDEX: Object = req("seed_index", U64);
/// Its scenario (canonical JSON): the box, grains and fluid the picture needs.
pub const SCENARIO_JSON: Object = req("scenario_json", Str);
/// Root: only the file's checksum.
pub const ROOT: GroupSchema = GroupSchema {
    path: "",
    datasets: &[],
    attrs: &[super::CONTENT_SHA256],
};
/// `movie/<m>`: one clip, its frames as in a job file's `frames` group.
pub const CLIP: GroupSchema = GroupSchema {
    path: "movie/<m>",
    datasets: &[
        required(job::FRAMES_T),
        required(job::FRAMES_SAMPLE),
        required(job::FRAMES_RADIUS),
        required(job::FRAMES_X),
        required(job::FRAMES_Y),
        required(job::FRAMES_U),
        required(job::FRAMES_CLASS),
        required(job::FRAMES_BED_SURFACE),
    ],
    attrs: &[
        ENSEMBLE,
        U_STAR,
        REASON,
        JOB_ID,
        SEED_INDEX,
        SCENARIO_JSON,
        required(job::FRAMES_WIDTH),
        required(job::FRAMES_CRITERION),
    ],
};
