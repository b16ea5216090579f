//! LLM providers, one folder each. A provider must:
//! - take its endpoint, model and credentials from a config with
//!   environment overrides, and never log the credentials;
//! - build its prompt with [`prompt`] (world, memory context, schema), so
//!   every provider asks the same question;
//! - parse the answer with [`sil_core::Plan::from_json`] and re-ask once
//!   with the reason when it is not a valid plan, then return
//!   [`crate::Error::InvalidAnswer`];
//! - return [`crate::Error::Backend`] when the server cannot be reached or
//!   fails, so the ensemble can fall back to the rules interpreter;
//! - say whether it waits on a network (`Interpreter::is_remote`).

pub mod openai;
pub mod prompt;
