//! After training: hit counts and label votes over all ranks, for rank 0 to write as a
//! single-process `somkit train` does ([`crate::training::write_results`]).

use anyhow::{Context, Result};
use somkit::{LabelVotes, Samples, Som};

use super::comm::Comm;

/// Samples won per unit, on rank 0, and (with labels) the votes stored in rank 0's map.
pub fn hits_and_votes(
    comm: &Comm,
    som: &mut Som,
    samples: &Samples,
    labels: Option<&[String]>,
) -> Result<Option<Vec<u64>>> {
    let bmus = som.bmus(samples).context("cannot find the best units")?;
    let mut hits = vec![0u64; som.units()];
    for b in &bmus {
        hits[b.unit] += 1;
    }
    let hits = comm.sum_counts(&hits);
    if let Some(labels) = labels {
        let mut classes: Vec<&str> = labels.iter().map(String::as_str).collect();
        classes.sort_unstable();
        classes.dedup();
        let classes = all_classes(comm, &classes);
        let c = classes.len();
        let mut votes = vec![0u64; som.units() * c];
        for (b, l) in bmus.iter().zip(labels) {
            let class = classes
                .binary_search_by(|x| x.as_str().cmp(l))
                .expect("the class list holds every rank's labels");
            votes[b.unit * c + class] += 1;
        }
        if let Some(votes) = comm.sum_counts(&votes) {
            let votes = LabelVotes::from_parts(classes, votes).context("no labels")?;
            som.set_labels(votes).context("cannot keep the labels")?;
        }
    }
    Ok(hits)
}

/// The sorted distinct labels of all ranks, on every rank.
fn all_classes(comm: &Comm, local: &[&str]) -> Vec<String> {
    let merged = comm.gather_bytes(&encode(local)).map(|parts| {
        let mut all: Vec<String> = parts.iter().flat_map(|p| decode(p)).collect();
        all.sort_unstable();
        all.dedup();
        all
    });
    let root_bytes = merged
        .map(|all| encode(&all.iter().map(String::as_str).collect::<Vec<_>>()))
        .unwrap_or_default();
    decode(&comm.broadcast_bytes(root_bytes))
}

/// Strings as (u32 length, bytes) pairs.
fn encode(strings: &[&str]) -> Vec<u8> {
    let mut out = Vec::new();
    for s in strings {
        out.extend_from_slice(&(s.len() as u32).to_le_bytes());
        out.extend_from_slice(s.as_bytes());
    }
    out
}

fn decode(mut bytes: &[u8]) -> Vec<String> {
    let mut out = Vec::new();
    while bytes.len() >= 4 {
        let len = u32::from_le_bytes(bytes[..4].try_into().expect("4 bytes")) as usize;
        out.push(String::from_utf8_lossy(&bytes[4..4 + len]).into_owned());
        bytes = &bytes[4 + len..];
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn labels_survive_the_encoding() {
        let labels = ["", "a", "b\nc", "ünï"];
        assert_eq!(decode(&encode(&labels)), labels);
        assert!(decode(&[]).is_empty());
    }
}
