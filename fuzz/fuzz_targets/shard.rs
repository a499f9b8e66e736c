//! `swirl merge`'s reading of sweep shard files
//! (`swirl_host::shard::decode` of a `swirl_host::sweep::Definition`) on
//! arbitrary bytes, and the merge of what it accepts.
//!
//! Invariants: reading and merging never panic; a file that reads is one
//! whose body matches its digest and whose runs are exactly slice K of N
//! (1 <= K <= N), each with the seed and value count its definition
//! gives; a merge of it alone either fails with a typed error or returns
//! every run in index order; an accepted file encodes back to a file that
//! reads to the same shard.
#![no_main]

use libfuzzer_sys::fuzz_target;
use std::path::{Path, PathBuf};
use swirl_host::shard::{Sharded, combine, decode, encode};
use swirl_host::sweep::runs::Definition;

fuzz_target!(|data: &[u8]| {
    let path = Path::new("shard-1-of-1.json");
    let Ok(file) = decode::<Definition>(path, data) else {
        return;
    };
    let (k, n) = file.shard;
    assert!(1 <= k && k <= n, "accepted shard {k}/{n}");
    let text = encode(&file).expect("an accepted shard encodes");
    let again = decode::<Definition>(path, text.as_bytes()).expect("its encoding reads");
    assert_eq!(again, file);
    let total = file.definition.total().expect("an accepted definition has a total");
    if let Ok((_, all)) = combine(vec![(PathBuf::from(path), file)]) {
        assert_eq!(all.len(), total);
        for (i, r) in all.iter().enumerate() {
            assert_eq!(Definition::index(r), i);
        }
    }
});
