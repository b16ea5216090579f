//! SmolLM2's tokenizer rebuilt from the GGUF metadata (digits split, byte
//! level without a prefix space, control tokens special) and the
//! re-quantized model's first prediction.
#![cfg(feature = "local-llm")]
#![allow(clippy::unwrap_used, clippy::expect_used)]

use sil_models::smollm::LocalLlm;
use sil_models::ModelStore;

#[test]
fn the_tokenizer_round_trips_the_chat_template_and_the_model_answers() {
    let llm = LocalLlm::from_store(&ModelStore::from_env().unwrap()).unwrap();
    let turn = "<|im_start|>assistant\n";
    let ids = llm.encode(turn).unwrap();
    assert_eq!(llm.decode(&ids).unwrap(), turn);
    // The ids Hugging Face's SmolLM2 tokenizer gives ("ass" + "istant").
    assert_eq!(ids, [1, 520, 9531, 198]);
    // Digits one by one; no prefix space added to a leading word.
    assert_eq!(llm.encode("2025").unwrap().len(), 4);
    assert_ne!(llm.encode("go").unwrap(), llm.encode(" go").unwrap());
    assert_eq!(
        llm.decode(&llm.encode("go to the kitchen, 1.5 m").unwrap())
            .unwrap(),
        "go to the kitchen, 1.5 m"
    );
    assert!(!llm.eos().is_empty());

    // The model continues a chat: the most likely next token after the
    // assistant tag is a real token, and sessions are independent.
    let prompt = llm
        .encode(
            "<|im_start|>user\nWhat is the capital of France?<|im_end|>\n<|im_start|>assistant\n",
        )
        .unwrap();
    let mut a = llm.session();
    let logits = a.feed(&prompt).unwrap();
    assert_eq!(logits.len(), llm.vocab().len());
    assert!(logits.iter().all(|l| l.is_finite()));
    let best = logits
        .iter()
        .enumerate()
        .max_by(|x, y| x.1.total_cmp(y.1))
        .unwrap()
        .0;
    let mut b = llm.session();
    assert_eq!(b.feed(&prompt).unwrap(), logits);
    println!("first answer token: {:?}", llm.vocab()[best]);
    assert!(llm.vocab()[best].trim().chars().any(char::is_alphanumeric));
}
