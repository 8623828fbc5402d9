# SPDX-License-Identifier: BSD-3-Clause
"""A Capytaine xarray Dataset passed to gyrowec.load_bem directly (issue 20):
the shared ellipsoid file opened with xarray, both as xarray reads it (the
'complex' dimension of re/im parts) and as Capytaine holds it in memory
(complex variables), gives the arrays of load_bem(path) bit for bit. Skipped
visibly without xarray (Debian: python3-xarray) or the shared data."""
import os
import unittest

import numpy as np

import gyrowec

try:
    import xarray
except ImportError:  # pragma: no cover - the skip below says so
    xarray = None

NC = os.path.join(os.environ.get("GW_DATA_DIR", ""), "hydro", "raw", "capytaine_ellipsoid",
                  "ellipsoid_hydrodynamics.nc")
FIELDS = ("bodies", "omega", "headings", "added_mass", "damping", "a_inf", "restoring", "excitation", "rho", "g",
          "depth")


def _arrays(bem):
    return {k: np.asarray(getattr(bem, k)) for k in FIELDS if getattr(bem, k, None) is not None}


def _readable():
    if not os.path.exists(NC):
        return False
    try:
        gyrowec.load_bem(NC)
    except gyrowec.Error as e:
        if e.status == "GW_EUNSUP":
            return False
        raise
    return True


@unittest.skipIf(xarray is None, "xarray not installed (Debian: apt-get install python3-xarray)")
@unittest.skipUnless(_readable(), "shared Capytaine file absent, or the library built without NetCDF")
class CapytaineDataset(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.ref = gyrowec.load_bem(NC)
        cls.ds = xarray.open_dataset(NC).load()

    def check_same(self, bem):
        a, b = _arrays(self.ref), _arrays(bem)
        self.assertGreaterEqual(len(a), 5, sorted(a))
        self.assertEqual(sorted(a), sorted(b))
        for k in a:
            np.testing.assert_array_equal(a[k], b[k], err_msg=k)

    def test_dataset_as_read(self):
        self.check_same(gyrowec.load_bem(self.ds))

    def test_dataset_with_complex_variables(self):
        ds = self.ds.copy()
        for name in list(ds.data_vars):
            if "complex" in ds[name].dims:
                v = ds[name]
                ds[name] = v.sel(complex="re", drop=True) + 1j * v.sel(complex="im", drop=True)
        ds = ds.drop_vars("complex")
        self.assertTrue(np.iscomplexobj(ds["excitation_force"].values))
        self.check_same(gyrowec.load_bem(ds))


if __name__ == "__main__":
    unittest.main()
