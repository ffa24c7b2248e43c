#!/usr/bin/python3
"""Generates the malformed/foreign table files of the bad-input corpus (committed; rerun to refresh).

small_range.h5   a valid table (values from the paper's eq 6 fit, synthetic) with L only in [0, 5]
wrong_version.h5 the same with schema_version = 99
truncated.h5     small_range.h5 cut to 40 % of its size
foreign.h5       an HDF5 file that is not a contact table (sealed, so the format check is reached)
not_hdf5.h5      a text file with an .h5 name

Table files carry the integrity seal of common/table/table_schema.hpp (a 512-byte HDF5 user block with the
FNV-1a hash of the rest of the file); seal() writes it the way common/table/table_seal.cpp does (tests import it).
"""
import os
import shutil

import h5py
import numpy as np

here = os.path.dirname(os.path.abspath(__file__))


SEAL_BLOCK = 512


def seal(path):
    """Writes the integrity seal into the user block of `path` (created with userblock_size=SEAL_BLOCK)."""
    with open(path, "rb") as f:
        f.seek(SEAL_BLOCK)
        rest = f.read()
    h = 14695981039346656037
    for b in rest:
        h = ((h ^ b) * 1099511628211) & 0xFFFFFFFFFFFFFFFF
    text = f"EHLB-TABLE-SEAL 1\nbytes {len(rest) + SEAL_BLOCK}\nfnv1a64 {h:016x}\n".encode()
    with open(path, "r+b") as f:
        f.write(text + b"\0" * (SEAL_BLOCK - len(text)))


def fit(M, L):
    p = ((4 - 0.2 * L) ** 7 + (3.5 + 0.1 * L) ** 7) ** (1 / 7)
    q = -(0.6 + 0.6 * (L + 3) ** -0.5)
    return 1 - p * M ** q


def table(path, version):
    M = np.geomspace(5, 2e4, 12)
    L = np.array([0.0, 2.5, 5.0])
    K = np.array([0.05, 0.2, 1.0])
    d = np.array([[[fit(m, l) for m in M] for l in L] for _ in K])
    with h5py.File(path, "w", userblock_size=SEAL_BLOCK) as f:
        f.attrs["format"] = "ehl-bearing contact table"
        f.attrs["schema_version"] = np.int64(version)
        for k, v in dict(program_version="test", git_commit="none", created="2026-12-13T00:00:00Z",
                         domain_rule="synthetic", viscosity="roelands", density="dowson-higginson",
                         sweep_config="synthetic (eq 6 fit)", failures="").items():
            f.attrs[k] = v
        f.attrs["grid"] = np.int64(0)
        f.attrs["z"] = 0.67
        f.attrs["p0"] = 1.96e8
        f.attrs["alpha_ref"] = 1e-8
        f["/axes/M"] = M
        f["/axes/L"] = L
        f["/axes/kappa"] = K
        for name, v in dict(delta_inf=d, hc=1 - d, hmin=0.7 * (1 - d), pmax=np.ones_like(d), residual=np.zeros_like(d),
                            wall_s=np.zeros_like(d)).items():
            f["/stiffness/" + name] = v
        f["/stiffness/status"] = np.zeros(d.shape, dtype=np.int32)
    seal(path)


def main():
    table(os.path.join(here, "small_range.h5"), 1)
    table(os.path.join(here, "wrong_version.h5"), 99)
    shutil.copy(os.path.join(here, "small_range.h5"), os.path.join(here, "truncated.h5"))
    size = os.path.getsize(os.path.join(here, "truncated.h5"))
    with open(os.path.join(here, "truncated.h5"), "r+b") as f:
        f.truncate(int(size * 0.4))
    with h5py.File(os.path.join(here, "foreign.h5"), "w", userblock_size=SEAL_BLOCK) as f:
        f["/data"] = np.arange(10.0)
    seal(os.path.join(here, "foreign.h5"))
    with open(os.path.join(here, "not_hdf5.h5"), "w") as f:
        f.write("this is a text file, not an HDF5 table\n")
    print("tables written in", here)


if __name__ == "__main__":
    main()
