//! The collective operations distributed training needs, on MPI's world communicator.
//!
//! Every reduction of floating-point numbers here runs in a fixed order — a binary tree
//! over the ranks, lower ranks on the left — so that a run gives the same result however
//! the messages arrive. Integer counts, minima and maxima are exact in any order and use
//! MPI's own reductions.

use anyhow::{anyhow, Result};
use mpi::collective::SystemOperation;
use mpi::datatype::Equivalence;
use mpi::topology::SimpleCommunicator;
use mpi::traits::*;
use somkit::BatchSums;

/// Elements per message: MPI counts are C `int`s, so longer buffers go in pieces.
const CHUNK: usize = 1 << 26;

/// This process's place in the job and the operations between the processes.
pub struct Comm {
    world: SimpleCommunicator,
    rank: usize,
    size: usize,
}

impl Comm {
    /// The world communicator of an initialised MPI universe.
    pub fn new(world: SimpleCommunicator) -> Self {
        let rank = world.rank() as usize;
        let size = world.size() as usize;
        Comm { world, rank, size }
    }

    /// This process's rank, from 0.
    pub fn rank(&self) -> usize {
        self.rank
    }

    pub fn size(&self) -> usize {
        self.size
    }

    /// Whether this is rank 0, the one that writes.
    pub fn is_root(&self) -> bool {
        self.rank == 0
    }

    /// Waits until every rank is here.
    pub fn barrier(&self) {
        self.world.barrier();
    }

    /// Ends every process of the job at once (for errors no other rank can know about).
    pub fn abort(&self, code: i32) -> ! {
        self.world.abort(code)
    }

    /// The status exchange: every rank says whether `local` succeeded, with `values`
    /// (the same number on every rank) when it did. Returns every rank's values when all
    /// succeeded; otherwise an error on every rank — the failing ranks' own, and on the
    /// others one naming the ranks that failed `what`.
    pub fn agree(&self, local: Result<Vec<u64>>, len: usize, what: &str) -> Result<Vec<Vec<u64>>> {
        let mut mine = vec![0u64; len + 1];
        let failure = match local {
            Ok(values) => {
                assert_eq!(values.len(), len, "every rank sends {len} values");
                mine[1..].copy_from_slice(&values);
                None
            }
            Err(e) => {
                mine[0] = 1;
                Some(e)
            }
        };
        let mut all = vec![0u64; (len + 1) * self.size];
        self.world.all_gather_into(&mine[..], &mut all[..]);
        let rows: Vec<&[u64]> = all.chunks_exact(len + 1).collect();
        let failed: Vec<usize> = (0..self.size).filter(|&r| rows[r][0] != 0).collect();
        if let Some(e) = failure {
            return Err(e.context(format!("rank {} of {}", self.rank, self.size)));
        }
        if !failed.is_empty() {
            let names: Vec<String> = failed.iter().map(|r| r.to_string()).collect();
            let (noun, verb) = if failed.len() == 1 {
                ("rank", "says")
            } else {
                ("ranks", "say")
            };
            return Err(anyhow!(
                "rank {} of {}: stopping, because {noun} {} could not {what} (its message {verb} why)",
                self.rank,
                self.size,
                names.join(", ")
            ));
        }
        Ok(rows.iter().map(|r| r[1..].to_vec()).collect())
    }

    /// Rank 0's result, on every rank: `Ok` with rank 0's buffer of `len` elements, or an
    /// error (rank 0's own there, "rank 0 could not `what`" elsewhere). Only rank 0's
    /// `local` is used.
    pub fn root_result<T: Equivalence + Copy + Default>(
        &self,
        local: Result<Vec<T>>,
        len: usize,
        what: &str,
    ) -> Result<Vec<T>> {
        let (mut status, mut buffer, failure) = match local {
            Ok(v) if self.is_root() => {
                assert_eq!(v.len(), len, "rank 0 sends {len} values");
                (0u8, v, None)
            }
            Ok(_) => (0u8, vec![T::default(); len], None),
            Err(e) => (1u8, vec![T::default(); len], Some(e)),
        };
        self.world.process_at_rank(0).broadcast_into(&mut status);
        if status != 0 {
            return Err(match failure {
                Some(e) if self.is_root() => e.context(format!("rank 0 of {}", self.size)),
                _ => anyhow!(
                    "rank {} of {}: stopping, because rank 0 could not {what} (its message says why)",
                    self.rank,
                    self.size
                ),
            });
        }
        self.broadcast(0, &mut buffer);
        Ok(buffer)
    }

    /// Broadcasts `buffer` from rank `root` to every rank (in pieces if long).
    pub fn broadcast<T: Equivalence>(&self, root: usize, buffer: &mut [T]) {
        let process = self.world.process_at_rank(root as i32);
        for piece in buffer.chunks_mut(CHUNK) {
            process.broadcast_into(piece);
        }
    }

    /// Element-wise minimum over the ranks, on every rank.
    pub fn min_f32(&self, local: &[f32]) -> Vec<f32> {
        self.all_reduce(local, SystemOperation::min())
    }

    /// Element-wise maximum over the ranks, on every rank.
    pub fn max_f32(&self, local: &[f32]) -> Vec<f32> {
        self.all_reduce(local, SystemOperation::max())
    }

    fn all_reduce(&self, local: &[f32], op: SystemOperation) -> Vec<f32> {
        let mut out = vec![0f32; local.len()];
        for (mine, all) in local.chunks(CHUNK).zip(out.chunks_mut(CHUNK)) {
            self.world.all_reduce_into(mine, all, op);
        }
        out
    }

    /// Element-wise sum of integer counts on rank 0 (`None` elsewhere); exact in any order.
    pub fn sum_counts(&self, local: &[u64]) -> Option<Vec<u64>> {
        let root = self.world.process_at_rank(0);
        if self.is_root() {
            let mut out = vec![0u64; local.len()];
            for (mine, all) in local.chunks(CHUNK).zip(out.chunks_mut(CHUNK)) {
                root.reduce_into_root(mine, all, SystemOperation::sum());
            }
            Some(out)
        } else {
            for mine in local.chunks(CHUNK) {
                root.reduce_into(mine, SystemOperation::sum());
            }
            None
        }
    }

    /// The sum over the ranks of `local`, on rank 0 (`None` elsewhere), added in the fixed
    /// order of [`tree_partners`].
    pub fn sum_f64(&self, local: Vec<f64>) -> Option<Vec<f64>> {
        let len = local.len();
        self.tree(
            local,
            |mine, from| {
                let mut theirs = vec![0f64; len];
                self.receive(from, &mut theirs);
                for (a, b) in mine.iter_mut().zip(&theirs) {
                    *a += b;
                }
                Ok(())
            },
            |mine, to| self.send(to, mine),
        )
        .expect("adding vectors cannot fail")
    }

    /// The merged batch sums of all ranks, on rank 0 (`None` elsewhere), merged in the
    /// fixed order of [`tree_partners`]. Every rank's sums must have the same shape.
    pub fn merge_sums(&self, local: BatchSums) -> Result<Option<BatchSums>> {
        let (units, dim, per_component) = (local.units(), local.dim(), local.count_cols() != 1);
        self.tree(
            local,
            |mine, from| {
                let mut theirs = BatchSums::zeros(units, dim, per_component);
                let (sums, counts) = theirs.buffers_mut();
                self.receive(from, sums);
                self.receive(from, counts);
                mine.merge(&theirs)?;
                Ok(())
            },
            |mine, to| {
                self.send(to, mine.sums());
                self.send(to, mine.counts());
            },
        )
    }

    /// Runs the reduction tree: receives and adds the partners' values in order, then
    /// sends the result on (or, on rank 0, returns it).
    fn tree<T>(
        &self,
        mut value: T,
        mut add_from: impl FnMut(&mut T, usize) -> Result<()>,
        send_to: impl Fn(&T, usize),
    ) -> Result<Option<T>> {
        let (children, parent) = tree_partners(self.rank, self.size);
        for child in children {
            add_from(&mut value, child)?;
        }
        match parent {
            Some(p) => {
                send_to(&value, p);
                Ok(None)
            }
            None => Ok(Some(value)),
        }
    }

    fn send<T: Equivalence>(&self, to: usize, buffer: &[T]) {
        let process = self.world.process_at_rank(to as i32);
        for piece in buffer.chunks(CHUNK) {
            process.send(piece);
        }
    }

    fn receive<T: Equivalence>(&self, from: usize, buffer: &mut [T]) {
        let process = self.world.process_at_rank(from as i32);
        for piece in buffer.chunks_mut(CHUNK) {
            process.receive_into(piece);
        }
    }

    /// Bytes from every rank, on rank 0 in rank order (`None` elsewhere).
    pub fn gather_bytes(&self, local: &[u8]) -> Option<Vec<Vec<u8>>> {
        if !self.is_root() {
            let len = [local.len() as u64];
            self.send(0, &len);
            self.send(0, local);
            return None;
        }
        let mut all = vec![local.to_vec()];
        for r in 1..self.size {
            let mut len = [0u64];
            self.receive(r, &mut len);
            let mut bytes = vec![0u8; len[0] as usize];
            self.receive(r, &mut bytes);
            all.push(bytes);
        }
        Some(all)
    }

    /// Rank 0's bytes on every rank.
    pub fn broadcast_bytes(&self, root_bytes: Vec<u8>) -> Vec<u8> {
        let mut len = [root_bytes.len() as u64];
        self.broadcast(0, &mut len);
        let mut bytes = if self.is_root() {
            root_bytes
        } else {
            vec![0u8; len[0] as usize]
        };
        self.broadcast(0, &mut bytes);
        bytes
    }
}

/// The reduction tree of `rank` among `size` ranks: the ranks it receives from, in the
/// order it adds them, and the rank it sends its sum to (none for rank 0). At step
/// s = 1, 2, 4, … a rank that is a multiple of 2s adds rank + s; the others send to rank
/// − s and stop. The sum is ((x₀ + x₁) + (x₂ + x₃)) + …, the same in every run.
pub fn tree_partners(rank: usize, size: usize) -> (Vec<usize>, Option<usize>) {
    let mut children = Vec::new();
    let mut step = 1;
    while step < size {
        if rank.is_multiple_of(2 * step) {
            if rank + step < size {
                children.push(rank + step);
            }
        } else {
            return (children, Some(rank - step));
        }
        step *= 2;
    }
    (children, None)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_tree_reaches_every_rank_once() {
        for size in 1..=17 {
            let mut received = vec![0usize; size];
            for rank in 0..size {
                let (children, parent) = tree_partners(rank, size);
                assert_eq!(parent.is_none(), rank == 0, "size {size} rank {rank}");
                for c in children {
                    received[c] += 1;
                    assert_eq!(tree_partners(c, size).1, Some(rank));
                }
            }
            assert_eq!(received[0], 0);
            assert!(received[1..].iter().all(|&n| n == 1), "size {size}");
        }
        assert_eq!(tree_partners(0, 4), (vec![1, 2], None));
        assert_eq!(tree_partners(2, 4), (vec![3], Some(0)));
        assert_eq!(tree_partners(5, 6), (vec![], Some(4)));
    }
}
