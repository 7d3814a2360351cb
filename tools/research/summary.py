"""Margins of the best detector over the paper's CRPFB, the
spectrogram-Viterbi peer and (when the bench ran it) the peer behind the
same front end, from a bench's json (markdown on stdout).

    python3 tools/research/summary.py docs/results/beyond/bench_main.json

A cell is Pd(best) - Pd(other) at one SNR. "smallest" is the least margin
over the SNRs where the other detector's Pd is at most 0.90, where a lead of
0.05 has room below Pd = 0.95 (above it every detector saturates).
"""

import json
import sys

ROOM = 0.90


def main():
    d = json.load(open(sys.argv[1]))
    dets = d["detectors"]
    snrs = d["snrs"]
    others = [k for k in ("crpfb", "soap", "soap-fe") if k in dets]
    for nz in d["noises"]:
        names = " / ".join(dets[k]["label"] for k in others)
        print(f"\n**{nz}**: Pd of the best detector − Pd of: {names}; {d['h1']} signals per point\n")
        print("| family | " + " | ".join(f"{s:+d} dB" for s in snrs) + " | smallest |")
        print("|---|" + "---|" * (len(snrs) + 1))
        for fam in d["families"]:
            b = dets["beyond"]["noise"][nz]["pd"][fam]
            pds = [dets[k]["noise"][nz]["pd"][fam] for k in others]
            cells = [" / ".join(f"{b[i] - p[i]:+.2f}" for p in pds) for i in range(len(snrs))]
            small = []
            for p in pds:
                live = [b[i] - p[i] for i in range(len(snrs)) if p[i] <= ROOM]
                small.append(f"{min(live):+.2f}" if live else "n/a")
            print(f"| {fam} | " + " | ".join(cells) + " | " + " / ".join(small) + " |")


if __name__ == "__main__":
    main()
