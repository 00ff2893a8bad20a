//! The motion-cueing (washout) algorithms: vehicle motion in, platform demand out.
