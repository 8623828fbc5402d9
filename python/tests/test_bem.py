# SPDX-License-Identifier: BSD-3-Clause
"""gyrowec.load_bem and the bulk path of gyrowec.load_hydro (run by ctest:
python_unittest). Truths: the C per-pair path (gw_hydro_load and its
per-row getters gw_hydro_get / gw_hydro_get_excitation / gw_hydro_ainf /
gw_hydro_restoring, called here through ctypes), the C bulk getters called
directly, the Capytaine folder's own KH.dat text file, and reciprocity.
Skipped when the shared raw files are absent (GW_DATA_DIR)."""
import ctypes as C
import math
import os
import unittest

import numpy as np

import gyrowec
from gyrowec import _lib

RAW = os.path.join(os.environ.get("GW_DATA_DIR", ""), "hydro", "raw")
ELLIPSOID = os.path.join(RAW, "capytaine_ellipsoid", "ellipsoid_hydrodynamics.nc")
FPSO = os.path.join(RAW, "wamit_numeric_fpso", "fpso.1")
CYL_OUT = os.path.join(RAW, "wamit_out_cylinder", "cyl.out")
NEMOH = os.path.join(RAW, "nemoh_v3_cylinder")
CSV = os.path.join(os.environ.get("GW_DATA_DIR", ""), "hydro", "cylinder_wamit.csv")

c = _lib.lib


def c_pair(path, i, j, body=0, heading=None):
    """One pair through gw_hydro_load and the per-row getters (the C path
    load_hydro used before the bulk getters)."""
    p = _lib.S["gw_hydro_load_params"]()
    c.gw_hydro_load_params_init(C.byref(p))
    p.dof_i, p.dof_j, p.body = i, j, body
    p.heading = math.nan if heading is None else heading
    h = C.c_void_p()
    st = c.gw_hydro_load(path.encode(), C.byref(p), C.byref(h))
    if st != 0:
        return None
    n = c.gw_hydro_size(h)
    w, a, b = np.empty(n), np.empty(n), np.empty(n)
    x = None
    dw, da, db = C.c_double(), C.c_double(), C.c_double()
    for k in range(n):
        assert c.gw_hydro_get(h, k, C.byref(dw), C.byref(da), C.byref(db)) == 0
        w[k], a[k], b[k] = dw.value, da.value, db.value
    if c.gw_hydro_has_excitation(h):
        x = np.empty(n, dtype=complex)
        for k in range(n):
            assert c.gw_hydro_get_excitation(h, k, C.byref(da), C.byref(db)) == 0
            x[k] = complex(da.value, db.value)
    v = C.c_double()
    ainf = v.value if c.gw_hydro_ainf(h, C.byref(v)) else None
    rest = v.value if c.gw_hydro_restoring(h, C.byref(v)) else None
    c.gw_hydro_free(h)
    return w, a, b, x, ainf, rest


def need(path):
    if not os.path.exists(path):
        raise unittest.SkipTest("shared raw BEM file %s not found (GW_DATA_DIR)" % path)


def need_reader(path):
    """need(path), and a library built with the reader of its format (NetCDF, HDF5)."""
    need(path)
    try:
        gyrowec.load_bem(path)
    except gyrowec.Error as e:
        if e.status == "GW_EUNSUP":
            raise unittest.SkipTest("this gyrowec was built without the reader of %s" % path)


# ---- a generated two-body WAMIT .out with known arrays (as tests/test_hydro_bem.c) ----
NB, NF, NH = 2, 12, 2


def abar(i, j, w):
    return (1.0 + 0.1 * (i + j) + 0.01 * i * j) / (1.0 + w * w) - 0.05 * (np.asarray(i) // 6 != np.asarray(j) // 6)


def bbar(i, j, w):
    return (0.2 + 0.02 * (i + j)) * w / (1.0 + w ** 4)


def xmod(i, h, w):
    return (1.0 + i + 0.5 * h) * math.exp(-0.1 * w)


def xpha(i, h, w):
    return float((i * 7 + h * 30 + int(round(10 * w))) % 360 - 180)


def cbar(b, i, j):
    return 1.0 + b + i if i == j else 0.1 * (i + j) + b


def write_two_body_out(path):
    nm = 6 * NB
    with open(path, "w") as f:
        f.write(" WAMIT  Version 7.2 (generated test fixture)\n\n")
        f.write(" Gravity:     9.80665                Length scale:        1.00000\n")
        f.write(" Water depth:        infinite\n\n")
        for b in range(NB):
            f.write(" Hydrostatic and gravitational restoring coefficients: \n")
            f.write(" C(3,3),C(3,4),C(3,5):  %.9E %.9E %.9E\n" % (cbar(b, 2, 2), cbar(b, 2, 3), cbar(b, 2, 4)))
            f.write(" C(4,4),C(4,5),C(4,6):  %.9E %.9E %.9E\n" % (cbar(b, 3, 3), cbar(b, 3, 4), cbar(b, 3, 5)))
            f.write("        C(5,5),C(5,6):  %.9E %.9E\n" % (cbar(b, 4, 4), cbar(b, 4, 5)))
        for title, scale, w in (("infinite                                 Wavenumber = zero", 1.0, 0.0),
                                ("zero                                 Wavenumber = infinite", 0.5, 1e3)):
            f.write("\n Wave period = %s\n    ADDED-MASS COEFFICIENTS\n     I     J         A(I,J)\n\n" % title)
            for i in range(nm):
                for j in range(nm):
                    f.write(" %5d %5d  %.9E\n" % (i + 1, j + 1, scale * abar(i, j, w)))
        for k in range(NF):
            w = 0.2 + 0.3 * k
            f.write("\n ************************************************************************\n\n")
            f.write(" Wave period (sec) =  %.9E        Wavenumber (kL) =  1.0E+00\n" % (2 * math.pi / w))
            f.write(" ------------------------------------------------------------------------\n\n\n")
            f.write("    ADDED-MASS AND DAMPING COEFFICIENTS\n     I     J         A(I,J)         B(I,J)\n\n")
            for i in range(nm):
                for j in range(nm):
                    f.write(" %5d %5d  %.9E  %.9E\n" % (i + 1, j + 1, abar(i, j, w), bbar(i, j, w)))
            f.write("\n\n    DIFFRACTION EXCITING FORCES AND MOMENTS\n\n")
            for h in range(NH):
                f.write("  Wave Heading (deg) :      %g\n\n     I     Mod[Xh(I)]     Pha[Xh(I)]\n\n" % (h * 90.0))
                for i in range(nm):
                    f.write(" %5d   %.9E   %g\n" % (i + 1, xmod(i, h, w), xpha(i, h, w)))
                f.write("\n")


class TwoBody(unittest.TestCase):
    """Every block, body and heading of a generated two-body file against the
    formulas that wrote it (WAMIT .out nondimensional: rho = 1025 default,
    g = 9.80665 from the file, L = 1)."""

    def test_arrays_are_the_written_ones(self):
        path = os.path.join(os.environ.get("GW_TMP_DIR", os.path.dirname(os.path.abspath(__file__))),
                            "py_bem_two_body.out")
        write_two_body_out(path)
        bem = gyrowec.load_bem(path)
        rho, g = 1025.0, 9.80665
        self.assertEqual((bem.bodies, bem.omega.size, bem.headings.size), (NB, NF, NH))
        self.assertEqual((bem.rho, bem.g), (rho, g))
        self.assertTrue(math.isinf(bem.depth))
        w = 0.2 + 0.3 * np.arange(NF)
        np.testing.assert_allclose(bem.omega, w, rtol=1e-9)
        np.testing.assert_allclose(bem.headings, [0.0, math.pi / 2], atol=1e-12)
        I, J = np.meshgrid(np.arange(12), np.arange(12), indexing="ij")
        for k in range(NF):
            np.testing.assert_allclose(bem.added_mass[k], rho * abar(I, J, w[k]), rtol=1e-8)
            np.testing.assert_allclose(bem.damping[k], rho * w[k] * bbar(I, J, w[k]), rtol=1e-8)
        np.testing.assert_allclose(bem.a_inf, rho * 0.5 * abar(I, J, 1e3), rtol=1e-8)
        a10, b10 = bem.block(1, 0)  # body 1 forces, body 0 motions
        np.testing.assert_array_equal(a10, bem.added_mass[:, 6:, :6])
        np.testing.assert_allclose(a10[3], rho * abar(I[6:, :6], J[6:, :6], w[3]), rtol=1e-8)
        for b in range(NB):
            self.assertAlmostEqual(bem.restoring[b, 2, 2] / (rho * g * cbar(b, 2, 2)), 1.0, places=9)
            self.assertAlmostEqual(bem.restoring[b, 4, 3] / (rho * g * cbar(b, 3, 4)), 1.0, places=9)
            for h in range(NH):
                for d in range(6):
                    i = 6 * b + d
                    want = np.array([rho * g * xmod(i, h, x) * np.exp(1j * math.radians(xpha(i, h, x)))
                                     for x in w])
                    np.testing.assert_allclose(bem.excitation[h, :, i], want, rtol=1e-8)
        # one pair of body 1 at 90 deg, through the bulk load_hydro
        hy = gyrowec.load_hydro(path, dof=(3, 5), body=1, heading=math.pi / 2)
        np.testing.assert_allclose(hy.added_mass, rho * abar(8, 10, w), rtol=1e-8)
        np.testing.assert_array_equal(hy.excitation, bem.excitation[1, :, 8])
        self.assertEqual(hy.a_inf, bem.a_inf[8, 10])
        self.assertEqual(hy.restoring, bem.restoring[1, 2, 4])
        with self.assertRaises(gyrowec.Error) as e:
            gyrowec.load_hydro(path, body=2)
        self.assertIn("0-based", str(e.exception))


class LoadBem(unittest.TestCase):
    def check_against_pairs(self, path, pairs_with_data, pairs=None):
        """pairs: the (i, j) compared (default all 36)."""
        bem = gyrowec.load_bem(path)
        n, m = bem.omega.size, 6 * bem.bodies
        self.assertEqual(bem.added_mass.shape, (n, m, m))
        self.assertEqual(bem.damping.shape, (n, m, m))
        self.assertTrue(np.all(np.diff(bem.omega) > 0))
        seen = 0
        for i, j in pairs or [(i, j) for i in range(1, 7) for j in range(1, 7)]:
            ref = c_pair(path, i, j)
            if ref is None:  # a pair the file does not give: zero in the matrices
                self.assertFalse(np.any(bem.added_mass[:, i - 1, j - 1]), (i, j))
                continue
            seen += 1
            w, a, b, x, ainf, rest = ref
            np.testing.assert_array_equal(bem.omega, w)
            np.testing.assert_array_equal(bem.added_mass[:, i - 1, j - 1], a, err_msg=str((i, j)))
            np.testing.assert_array_equal(bem.damping[:, i - 1, j - 1], b, err_msg=str((i, j)))
            if x is not None:
                np.testing.assert_array_equal(bem.excitation[0, :, i - 1], x, err_msg=str((i, j)))
            if ainf is not None:
                self.assertEqual(bem.a_inf[i - 1, j - 1], ainf, (i, j))
            if rest is not None:
                self.assertEqual(bem.restoring[0, i - 1, j - 1], rest, (i, j))
            # the bulk load_hydro equals the per-row C path
            h = gyrowec.load_hydro(path, dof=(i, j))
            np.testing.assert_array_equal(h.omega, w)
            np.testing.assert_array_equal(h.added_mass, a)
            np.testing.assert_array_equal(h.damping, b)
            if x is None:
                self.assertIsNone(h.excitation)
            else:
                np.testing.assert_array_equal(h.excitation, x)
            self.assertEqual(h.a_inf, ainf)
            self.assertEqual(h.restoring, rest)
        self.assertGreaterEqual(seen, pairs_with_data)
        return bem

    def test_ellipsoid_capytaine(self):
        need_reader(ELLIPSOID)
        bem = self.check_against_pairs(ELLIPSOID, 36)
        self.assertEqual(bem.bodies, 1)
        self.assertEqual(bem.omega.size, 308)
        np.testing.assert_array_equal(bem.headings, [0.0])
        self.assertEqual((bem.rho, bem.g), (1000.0, 9.81))
        self.assertTrue(math.isinf(bem.depth))  # water_depth = inf: deep water (issue 21)
        self.assertIsNone(bem.a_inf)  # Capytaine file without A_inf
        self.assertEqual(bem.excitation.shape, (1, 308, 6))
        # restoring equals the folder's own KH.dat (text written by Capytaine)
        kh = np.loadtxt(os.path.join(os.path.dirname(ELLIPSOID), "KH.dat"))
        np.testing.assert_allclose(bem.restoring[0], kh, rtol=1e-6, atol=1e-6 * np.abs(kh).max())
        # reciprocity of the radiation (A_ij = A_ji) on the surge-pitch coupling: the
        # panel solution is symmetric to its discretisation error (measured 5.2e-3 of max|A15|)
        a = bem.added_mass
        self.assertLess(np.abs(a[:, 0, 4] - a[:, 4, 0]).max(), 1e-2 * np.abs(a[:, 0, 4]).max())
        self.assertGreater(np.abs(a[:, 0, 4]).max(), 1e-2 * np.abs(a[:, 0, 0]).max())  # not zero
        # the bulk getters themselves: one block call, the same numbers
        A, B = np.empty((308, 6, 6)), np.empty((308, 6, 6))
        self.assertEqual(c.gw_bem_get_radiation(bem._b, 0, 0, A.ctypes.data_as(C.POINTER(C.c_double)),
                                                B.ctypes.data_as(C.POINTER(C.c_double))), 0)
        blk_a, blk_b = bem.block(0, 0)
        np.testing.assert_array_equal(blk_a, A)
        np.testing.assert_array_equal(blk_b, B)
        with self.assertRaises(ValueError):
            bem.block(1, 0)
        with self.assertRaises(ValueError):
            bem.pair(0, (0, 5))

    def test_fpso_wamit_numeric(self):
        need(FPSO)
        bem = self.check_against_pairs(FPSO, 10)
        self.assertIsNotNone(bem.a_inf)  # WAMIT .1 has the infinite-frequency rows
        np.testing.assert_allclose(bem.a_inf, bem.a_inf.T, rtol=0,
                                   atol=1e-3 * np.abs(np.diag(bem.a_inf)).max())
        self.assertGreater(bem.headings.size, 1)
        # each heading's excitation through the pair path too
        for k, beta in enumerate(bem.headings):
            ref = c_pair(FPSO, 3, 3, heading=float(beta))
            np.testing.assert_array_equal(bem.excitation[k, :, 2], ref[3])
            h = gyrowec.load_hydro(FPSO, dof=(3, 3), heading=float(beta))
            np.testing.assert_array_equal(h.excitation, ref[3])

    def test_cylinder_out_and_nemoh_and_csv(self):
        some = [(1, 1), (2, 2), (3, 3), (4, 4), (5, 5), (6, 6), (1, 5), (5, 1), (2, 4), (3, 5)]
        for path, pairs in ((CYL_OUT, 4), (NEMOH, 4), (CSV, 1)):
            with self.subTest(path=path):
                need(path)
                self.check_against_pairs(path, pairs, some)

    def test_errors(self):
        with self.assertRaises(gyrowec.Error) as e:
            gyrowec.load_bem(os.path.join(RAW, "no_such_file.nc"))
        self.assertIn(e.exception.status, ("GW_EIO", "GW_EPARSE"))
        need_reader(ELLIPSOID)
        with self.assertRaises(gyrowec.Error) as e:  # the pair path's refusal, with its log
            gyrowec.load_hydro(ELLIPSOID, body=1)
        self.assertEqual(e.exception.status, "GW_EINVAL")
        self.assertIn("0-based", str(e.exception))


if __name__ == "__main__":
    unittest.main()
