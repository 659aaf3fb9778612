//! The parse stage: `.rt` text → `SceneDesc`, purely syntactic, every field
//! with its span, every error collected.
