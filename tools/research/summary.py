"""Margins of the best detector over the paper's CRPFB and the
spectrogram-Viterbi peer, from a bench's json (markdown on stdout).

    python3 tools/research/summary.py docs/results/beyond/bench_main.json
"""

import json
import sys


def main():
    d = json.load(open(sys.argv[1]))
    dets = d["detectors"]
    snrs = d["snrs"]
    for nz in d["noises"]:
        print(f"\n**{nz}**: Pd of the best detector − Pd of the CRPFB / − Pd of the peer, "
              f"{d['h1']} signals per point\n")
        print("| family | " + " | ".join(f"{s:+d} dB" for s in snrs) + " | smallest |")
        print("|---|" + "---|" * (len(snrs) + 1))
        for fam in d["families"]:
            b = dets["beyond"]["noise"][nz]["pd"][fam]
            c = dets["crpfb"]["noise"][nz]["pd"][fam]
            s = dets["soap"]["noise"][nz]["pd"][fam]
            cells = [f"{x - y:+.2f} / {x - z:+.2f}" for x, y, z in zip(b, c, s)]
            # where every detector is above 0.95 the margin cannot be 0.05
            live = [i for i in range(len(snrs)) if min(b[i], c[i], s[i]) < 0.95]
            small = min(min(b[i] - c[i], b[i] - s[i]) for i in live) if live else float("nan")
            print(f"| {fam} | " + " | ".join(cells) + f" | {small:+.2f} |")


if __name__ == "__main__":
    main()
