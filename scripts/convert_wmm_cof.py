#!/usr/bin/env python3
"""Converts NOAA/NCEI's WMM coefficient file (WMM2025.COF) into the two files GeographicLib's
MagneticModel reads (docs/earth-field.md, "The model files"):

  <name>.wmm      the metadata, a text file that starts "WMMF-1" and holds one "Key value" a line;
  <name>.wmm.cof  the coefficients, binary: an 8-character ID, then for the main field and for
                  its secular variation one block each of int32 N, int32 M (little-endian), the
                  cosine coefficients C[n][m] and the sine coefficients S[n][m] as little-endian
                  float64, "column major": m = 0..M, and for each m, n = m..N. C holds the
                  (n, m) = (0, 0) term, which must be 0; S starts at m = 1.

GeographicLib's MagneticModel.cpp and SphericalEngine::coeff::readcoeffs read exactly this
layout (Csize = (M+1)(2N-M+2)/2, Ssize = Csize - (N+1)); with NumModels 1 the second block is
the rate of change, per year, of the first. The coefficients stay in nT and nT/yr, Schmidt
semi-normalised, as in the COF file.

The output depends on the input bytes only (no clock, no locale), so that a test can re-run
this script and require the committed files to be byte-identical to its output.

usage: convert_wmm_cof.py WMM2025.COF OUTPUT_DIR [--name wmm2025]
"""

import argparse
import os
import struct
import sys

# WMM2025 technical report (NOAA/NCEI and BGS): the model is valid for five years from its epoch,
# from 1 km below to 850 km above the WGS84 ellipsoid; its reference radius is 6371.2 km.
VALIDITY_YEARS = 5
MIN_HEIGHT_M = -1000
MAX_HEIGHT_M = 850000
RADIUS_M = 6371200


def read_cof(path):
    """(epoch, model name, release date "MM/DD/YYYY", {(n, m): (g, h, dg, dh)}, max degree)."""
    with open(path, "r", encoding="ascii") as f:
        lines = f.read().splitlines()
    header = lines[0].split()
    if len(header) != 3:
        raise ValueError(f"{path}: line 1 must be 'EPOCH MODEL DATE', got {lines[0]!r}")
    epoch, model, release = float(header[0]), header[1], header[2]
    terms = {}
    for number, line in enumerate(lines[1:], start=2):
        fields = line.split()
        if not fields:
            continue
        if set(line.strip()) == {"9"}:  # the file ends with lines of nines
            break
        if len(fields) != 6:
            raise ValueError(f"{path}: line {number} must hold n m g h dg dh, got {line!r}")
        n, m = int(fields[0]), int(fields[1])
        if not (1 <= n and 0 <= m <= n) or (n, m) in terms:
            raise ValueError(f"{path}: line {number}: bad or repeated degree and order {n} {m}")
        terms[(n, m)] = tuple(float(x) for x in fields[2:])
    degree = max(n for n, _ in terms)
    missing = [(n, m) for n in range(1, degree + 1) for m in range(n + 1) if (n, m) not in terms]
    if missing:
        raise ValueError(f"{path}: no coefficients for (n, m) = {missing[:3]}…")
    return epoch, model, release, terms, degree


def block(terms, degree, column):
    """One coefficient block in GeographicLib's layout: `column` 0/1 takes g/h (main field), 2/3
    dg/dh (secular variation)."""
    cosine, sine = [], []
    for m in range(degree + 1):
        for n in range(m, degree + 1):
            g, h = (0.0, 0.0) if n == 0 else (terms[(n, m)][column], terms[(n, m)][column + 1])
            cosine.append(g)
            if m > 0:
                sine.append(h)
    assert len(cosine) == (degree + 1) * (degree + 2) // 2  # Csize(N, N)
    assert len(sine) == len(cosine) - (degree + 1)  # Ssize(N, N)
    return struct.pack("<ii", degree, degree) + struct.pack(f"<{len(cosine)}d", *cosine) + struct.pack(
        f"<{len(sine)}d", *sine
    )


def metadata(name, model, epoch, release, cof_name, model_id):
    month, day, year = release.split("/")
    epoch_text = f"{epoch:g}"
    return "\n".join(
        [
            "WMMF-1",
            "# A World Magnetic Model in GeographicLib's Magnetic Model Format 1, converted by",
            f"# compensim's scripts/convert_wmm_cof.py from {cof_name}.",
            "# The WMM is produced by NOAA's National Centers for Environmental Information and the",
            "# British Geological Survey; it is in the public domain, not subject to copyright",
            "# (resources/magnetic/README.md).",
            f"Name            {name}",
            f"Description     World Magnetic Model {model.replace('WMM-', '')}",
            "URL             https://www.ncei.noaa.gov/products/world-magnetic-model",
            "Publisher       National Oceanic and Atmospheric Administration",
            f"ReleaseDate     {year}-{month}-{day}",
            "DataVersion     1",
            f"Radius          {RADIUS_M}",
            "NumModels       1",
            f"Epoch           {epoch_text}",
            f"DeltaEpoch      {VALIDITY_YEARS}",
            f"MinTime         {epoch_text}",
            f"MaxTime         {epoch + VALIDITY_YEARS:g}",
            f"MinHeight       {MIN_HEIGHT_M}",
            f"MaxHeight       {MAX_HEIGHT_M}",
            "Normalization   Schmidt",
            "ByteOrder       Little",
            "Type            Linear",
            f"ID              {model_id}",
            "",
        ]
    )


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("cof", help="the WMM coefficient file, e.g. WMM2025.COF")
    parser.add_argument("output_dir")
    parser.add_argument("--name", default="wmm2025", help="file name of the model (default wmm2025)")
    args = parser.parse_args(argv)
    epoch, model, release, terms, degree = read_cof(args.cof)
    model_id = (model.replace("-", "") + "A")[:8]  # GeographicLib's IDs are 8 characters
    if len(model_id) != 8:
        raise ValueError(f"cannot make an 8-character ID from the model name {model!r}")
    os.makedirs(args.output_dir, exist_ok=True)
    base = os.path.join(args.output_dir, args.name + ".wmm")
    with open(base, "w", encoding="ascii", newline="\n") as f:
        f.write(metadata(args.name, model, epoch, release, os.path.basename(args.cof), model_id))
    with open(base + ".cof", "wb") as f:
        f.write(model_id.encode("ascii"))
        f.write(block(terms, degree, 0))  # the main field at the epoch, nT
        f.write(block(terms, degree, 2))  # its secular variation, nT/yr
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
