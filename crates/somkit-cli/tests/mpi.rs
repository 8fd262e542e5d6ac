//! Distributed training under `mpirun` (built only with `--features mpi`).
