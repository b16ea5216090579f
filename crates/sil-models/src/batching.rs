//! Grouping sentences into padded batches by length.
//!
//! sentence-transformers pads every sentence of a batch of 32 to the longest
//! one, so one 384-token sentence makes 31 short ones cost 384 tokens each.
//! Here sentences are sorted by length and a batch is closed when it is full,
//! when it would exceed a token budget, or when the next sentence is less than
//! half as long as the batch's longest (so padding never exceeds half a batch).

/// Plans batches over `lengths`: each batch is a list of indices into `lengths`,
/// longest first. Every index appears exactly once.
pub fn plan_batches(lengths: &[usize], max_batch: usize, max_tokens: usize) -> Vec<Vec<usize>> {
    let max_batch = max_batch.max(1);
    let mut order: Vec<usize> = (0..lengths.len()).collect();
    order.sort_by(|&a, &b| lengths[b].cmp(&lengths[a]).then(a.cmp(&b)));
    let mut batches: Vec<Vec<usize>> = Vec::new();
    let mut current: Vec<usize> = Vec::new();
    for i in order {
        let longest = current.first().map_or(lengths[i], |&j| lengths[j]);
        let fits = current.len() < max_batch
            && (current.len() + 1) * longest <= max_tokens.max(longest)
            && lengths[i] * 2 >= longest;
        if !current.is_empty() && !fits {
            batches.push(std::mem::take(&mut current));
        }
        current.push(i);
    }
    if !current.is_empty() {
        batches.push(current);
    }
    batches
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_index_once_and_long_sentence_alone() {
        let mut lengths = vec![10usize; 40];
        lengths[7] = 384;
        let batches = plan_batches(&lengths, 32, 4096);
        let mut seen: Vec<usize> = batches.iter().flatten().copied().collect();
        seen.sort_unstable();
        assert_eq!(seen, (0..40).collect::<Vec<_>>());
        assert_eq!(batches[0], vec![7]);
        assert!(batches.iter().all(|b| b.len() <= 32));
        assert_eq!(batches.len(), 3); // [384], 32 × 10, 7 × 10
    }

    #[test]
    fn token_budget_splits_batches() {
        let lengths = vec![100usize; 10];
        let batches = plan_batches(&lengths, 32, 300);
        assert!(batches.iter().all(|b| b.len() <= 3));
        assert_eq!(batches.iter().map(Vec::len).sum::<usize>(), 10);
    }

    #[test]
    fn empty_input_gives_no_batches() {
        assert!(plan_batches(&[], 32, 4096).is_empty());
    }
}
