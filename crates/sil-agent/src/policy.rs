//! The cut-offs of the turn's choice between acting, confirming and asking
//! (paper §III-B), and of what its questions offer: one struct, part of
//! [`crate::AgentConfig`], read by the pure decision
//! (`agent/decide.rs`) and by the stage that words a question.

/// When the agent asks rather than acts, and what a question offers.
#[derive(Debug, Clone, PartialEq)]
pub struct Policy {
    /// Whether the agent asks for clarification at all.
    pub clarify: bool,
    /// Times the same question is asked for one command before the agent
    /// gives up and says what it did not understand.
    pub max_clarifications: usize,
    /// Options offered in a clarification question.
    pub max_options: usize,
    /// Ask when at least this share of the ensemble's members reads a
    /// different place than the consensus (the destination is in doubt
    /// even when ρ is not low); 0.4 = two of five members, so one hot
    /// member drawing an unlikely reading does not make the agent ask.
    pub place_disagreement: f32,
    /// Ask when the interpreter's own probability of the consensus reading
    /// (e^score, for interpreters that report ln p) is below this: "turn"
    /// (left or right), "go to the office" (which of four).
    pub min_reading_probability: f32,
    /// Name-match score at which a place of the map is offered for words
    /// that name no known place (after the dialogue's recent places).
    pub resembling_place_score: f64,
    /// Name-match score at which a place is listed as close to words that
    /// a first question did not clear up.
    pub near_name_score: f64,
    /// How many such close names the second question lists.
    pub near_names: usize,
    /// MiniLM similarity a past command needs for its plan to be offered
    /// as an option (belief-aware retrieval).
    pub retrieved_similarity: f32,
    /// Longest answer, in words, that is read as only naming the place (or
    /// object) the question asked for ("the kitchen"); longer ones are a
    /// new instruction.
    pub naming_answer_words: usize,
}

impl Default for Policy {
    fn default() -> Self {
        Self {
            clarify: true,
            max_clarifications: 2,
            max_options: 3,
            place_disagreement: 0.4,
            min_reading_probability: 0.6,
            resembling_place_score: 0.8,
            near_name_score: 0.3,
            near_names: 3,
            retrieved_similarity: 0.6,
            naming_answer_words: 6,
        }
    }
}
