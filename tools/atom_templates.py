#!/usr/bin/env python3
"""Regenerates renderer/data/atom_templates.tsv and renderer/data/atom_reference_duplex.pdb.

Provenance: the atom positions come from Open Babel's FASTA reader (Debian package `openbabel`,
`obabel -ifasta`), which builds an ideal B-DNA double helix (10 bp per turn) from a sequence using
its built-in nucleotide residue templates. Open Babel writes the atoms without residue names, in a
fixed order per residue (P, OP1, OP2, O5', C5', C4', O4', C3', O3', C2', C1', then the base atoms in
PDB order); this script names them by that order and checks every expected covalent bond length, so
a change in Open Babel's output fails loudly instead of producing a wrong table.

Each nucleotide's oxDNA frame is computed from its heavy atoms with the convention of the oxDNA
analysis tools' PDB converter (re-implemented here): r = mean of the nucleotide's heavy atoms;
a3 = mean normal of the triangles spanned by the six ring atoms C2 C4 C5 C6 N1 N3, oriented along
C3'->C5' (oxDNA's a3 points towards the 5' neighbour); a1 = normalised sum of N3-C6, C2-N1, C4-C5
(pyrimidines) or N1-C4, C2-N3, C6-C5 (purines), made orthogonal to a3; a2 = a3 x a1.
The template of a base type is the mean, over all nucleotides of that type, of the atoms' local
coordinates (x along a1, y along a2, z along a3, in Angstrom). Van der Waals radii: Bondi (1964).

Usage: python3 tools/atom_templates.py [--repo DIR]   (needs `obabel` on PATH)
"""
import argparse
import math
import os
import subprocess
import tempfile

TEMPLATE_SEQUENCE = "ACGTACGTACGTACGTACGT"   # 5'->3' strand; the complement is built too
REFERENCE_SEQUENCE = "GATTACAGCCTG"          # a different duplex, used by the renderer's test
BACKBONE = ["P", "OP1", "OP2", "O5'", "C5'", "C4'", "O4'", "C3'", "O3'", "C2'", "C1'"]
BASES = {
    "A": ["N9", "C8", "N7", "C5", "C6", "N6", "N1", "C2", "N3", "C4"],
    "C": ["N1", "C2", "O2", "N3", "C4", "N4", "C5", "C6"],
    "G": ["N9", "C8", "N7", "C5", "C6", "O6", "N1", "C2", "N2", "N3", "C4"],
    "T": ["N1", "C2", "O2", "N3", "C4", "O4", "C5", "C7", "C6"],
}
BONDS_BACKBONE = [("P", "OP1"), ("P", "OP2"), ("P", "O5'"), ("O5'", "C5'"), ("C5'", "C4'"),
                  ("C4'", "O4'"), ("C4'", "C3'"), ("C3'", "O3'"), ("C3'", "C2'"), ("C2'", "C1'"),
                  ("C1'", "O4'")]
BONDS_BASE = {
    "A": [("C1'", "N9"), ("N9", "C8"), ("C8", "N7"), ("N7", "C5"), ("C5", "C6"), ("C6", "N6"),
          ("C6", "N1"), ("N1", "C2"), ("C2", "N3"), ("N3", "C4"), ("C4", "C5"), ("C4", "N9")],
    "G": [("C1'", "N9"), ("N9", "C8"), ("C8", "N7"), ("N7", "C5"), ("C5", "C6"), ("C6", "O6"),
          ("C6", "N1"), ("N1", "C2"), ("C2", "N2"), ("C2", "N3"), ("N3", "C4"), ("C4", "C5"),
          ("C4", "N9")],
    "C": [("C1'", "N1"), ("N1", "C2"), ("C2", "O2"), ("C2", "N3"), ("N3", "C4"), ("C4", "N4"),
          ("C4", "C5"), ("C5", "C6"), ("C6", "N1")],
    "T": [("C1'", "N1"), ("N1", "C2"), ("C2", "O2"), ("C2", "N3"), ("N3", "C4"), ("C4", "O4"),
          ("C4", "C5"), ("C5", "C7"), ("C5", "C6"), ("C6", "N1")],
}
BONDI_RADIUS = {"C": 1.70, "N": 1.55, "O": 1.52, "P": 1.80, "H": 1.20}
COMPLEMENT = {"A": "T", "T": "A", "C": "G", "G": "C"}


def sub(a, b): return [a[i] - b[i] for i in range(3)]
def add(a, b): return [a[i] + b[i] for i in range(3)]
def scale(a, s): return [x * s for x in a]
def dot(a, b): return sum(a[i] * b[i] for i in range(3))
def norm(a): return math.sqrt(dot(a, a))
def unit(a): return scale(a, 1.0 / norm(a))
def cross(a, b): return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]


def run_obabel(sequence):
    with tempfile.TemporaryDirectory() as tmp:
        fasta = os.path.join(tmp, "seq.fa")
        with open(fasta, "w") as f:
            f.write(">duplex\n" + sequence + "\n")
        out = subprocess.run(["obabel", "-ifasta", fasta, "-opdb"], check=True, capture_output=True,
                             text=True).stdout
    atoms = []
    for line in out.splitlines():
        if line.startswith(("ATOM", "HETATM")):
            element = line[76:78].strip()
            if element != "H":
                atoms.append((element, [float(line[30:38]), float(line[38:46]), float(line[46:54])]))
    return atoms


def split_residues(atoms, sequence):
    """Names Open Babel's heavy atoms residue by residue; drops the terminal phosphate oxygens."""
    strands = [sequence, "".join(COMPLEMENT[b] for b in reversed(sequence))]
    letters = strands[0] + strands[1]
    residues, i = [], 0
    for k, base in enumerate(letters):
        while atoms[i][0] != "P":  # a terminal OP3 before a strand's first phosphorus
            i += 1
        names = BACKBONE + BASES[base]
        chunk = atoms[i:i + len(names)]
        elements = "".join(a[0] for a in chunk)
        expected = "".join(n[0] for n in names)
        if elements != expected:
            raise SystemExit(f"residue {k} ({base}): elements {elements}, expected {expected}")
        res = {n: a[1] for n, a in zip(names, chunk)}
        for p, q in BONDS_BACKBONE + BONDS_BASE[base]:
            d = norm(sub(res[p], res[q]))
            if not 1.10 < d < 1.80:  # Open Babel's cytosine has N3-C4 = 1.15 A
                raise SystemExit(f"residue {k} ({base}): bond {p}-{q} is {d:.3f} A: unexpected layout")
        residues.append((base, 0 if k < len(sequence) else 1, names, res))
        i += len(names)
    return residues


def ox_frame(base, res):
    r = scale([sum(c) for c in zip(*res.values())], 1.0 / len(res))
    ring = ["C2", "C4", "C5", "C6", "N1", "N3"]
    ref = sub(res["C5'"], res["C3'"])
    a3 = [0.0, 0.0, 0.0]
    for x in ring:
        for y in ring:
            for z in ring:
                if len({x, y, z}) < 3:
                    continue
                n = unit(cross(unit(sub(res[x], res[y])), unit(sub(res[x], res[z]))))
                a3 = add(a3, n if dot(n, ref) >= 0 else scale(n, -1.0))
    a3 = unit(a3)
    pairs = ([("N3", "C6"), ("C2", "N1"), ("C4", "C5")] if base in "CT"
             else [("N1", "C4"), ("C2", "N3"), ("C6", "C5")])
    a1 = [0.0, 0.0, 0.0]
    for p, q in pairs:
        a1 = add(a1, unit(sub(res[p], res[q])))
    a1 = unit(sub(a1, scale(a3, dot(a1, a3))))
    return r, a1, cross(a3, a1), a3


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--repo", default=os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
    args = ap.parse_args()
    data = os.path.join(args.repo, "renderer", "data")
    version = subprocess.run(["obabel", "-V"], capture_output=True, text=True).stdout.strip()

    sums, counts, spread = {}, {}, 0.0
    residues = split_residues(run_obabel(TEMPLATE_SEQUENCE), TEMPLATE_SEQUENCE)
    local_all = []
    for base, _, names, res in residues:
        r, a1, a2, a3 = ox_frame(base, res)
        local = {n: [dot(sub(res[n], r), e) for e in (a1, a2, a3)] for n in names}
        local_all.append((base, local))
        counts[base] = counts.get(base, 0) + 1
        acc = sums.setdefault(base, {n: [0.0, 0.0, 0.0] for n in names})
        for n in names:
            acc[n] = add(acc[n], local[n])
    templates = {b: {n: scale(v, 1.0 / counts[b]) for n, v in acc.items()} for b, acc in sums.items()}
    for base, local in local_all:
        for n, v in local.items():
            spread = max(spread, norm(sub(v, templates[base][n])))

    with open(os.path.join(data, "atom_templates.tsv"), "w") as f:
        f.write("# SynopSet atom templates: heavy atoms of each DNA nucleotide in its oxDNA frame.\n")
        f.write(f"# Generated by tools/atom_templates.py from {version} (Debian package openbabel),\n")
        f.write(f"# ideal B-DNA duplex built by `obabel -ifasta` from 5'-{TEMPLATE_SEQUENCE}-3' and its complement.\n")
        f.write("# Frame: origin r = mean of the heavy atoms, x = a1, y = a2 = a3 x a1, z = a3 (see the script).\n")
        f.write(f"# Coordinates in Angstrom; radius = Bondi (1964) van der Waals radius. Max deviation of a\n")
        f.write(f"# single nucleotide from its type's mean: {spread:.4f} A.\n")
        f.write("base\tatom\telement\tx\ty\tz\tradius\n")
        for base in "ACGT":
            for n in BACKBONE + BASES[base]:
                x, y, z = templates[base][n]
                f.write(f"{base}\t{n}\t{n[0]}\t{x:.4f}\t{y:.4f}\t{z:.4f}\t{BONDI_RADIUS[n[0]]:.2f}\n")

    ref = split_residues(run_obabel(REFERENCE_SEQUENCE), REFERENCE_SEQUENCE)
    with open(os.path.join(data, "atom_reference_duplex.pdb"), "w") as f:
        f.write(f"REMARK   1 Ideal B-DNA duplex 5'-{REFERENCE_SEQUENCE}-3' + complement from {version}\n")
        f.write("REMARK   1 (obabel -ifasta), heavy atoms, named by tools/atom_templates.py.\n")
        serial = 1
        for k, (base, chain, names, res) in enumerate(ref):
            for n in names:
                x, y, z = res[n]
                f.write(f"ATOM  {serial:5d} {n:<4s}  D{base} {'AB'[chain]}{k + 1:4d}    "
                        f"{x:8.3f}{y:8.3f}{z:8.3f}  1.00  0.00          {n[0]:>2s}\n")
                serial += 1
        f.write("END\n")
    print(f"templates: {sum(len(t) for t in templates.values())} atoms over A C G T; spread {spread:.4f} A")


if __name__ == "__main__":
    main()
