"""Writes the NPY fixtures of the tests with numpy itself (run: python3 make_npy_fixtures.py)."""
import numpy as np

a = np.array([[0.5, -1.25], [3.0, 4.0], [1e-3, np.nan]])
b = np.arange(12).reshape(4, 3) * 0.25

np.save("f32_le_3x2.npy", a.astype("<f4"))
np.save("f64_be_3x2.npy", a.astype(">f8"))
np.save("f32_fortran_4x3.npy", np.asfortranarray(b.astype("<f4")))
np.save("f64_be_fortran_4x3.npy", np.asfortranarray(b.astype(">f8")))
np.save("f64_1d.npy", np.array([1.0, 2.5, -3.0, 0.0]))
np.save("i64.npy", np.arange(3, dtype="<i8"))
np.save("c64.npy", np.zeros(3, dtype="<c8"))
np.save("f32_3d.npy", np.zeros((2, 2, 2), dtype="<f4"))
np.save("f32_0d.npy", np.float32(1.0))
np.save("structured.npy", np.zeros(2, dtype=[("x", "<f4"), ("y", "<f4")]))
with open("f32_v2_3x2.npy", "wb") as f:
    np.lib.format.write_array(f, a.astype("<f4"), version=(2, 0))
np.save("f32_inf_2x2.npy", np.array([[1, 2], [np.inf, 4]], dtype="<f4"))
