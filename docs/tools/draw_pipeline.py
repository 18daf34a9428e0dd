#!/usr/bin/python3
"""Draws docs/img/pipeline.png: the stages of libsmps in the order data flows
through them, each with its folder and the strategies a scene selects.

    /usr/bin/python3 docs/tools/draw_pipeline.py
"""
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.patches import FancyBboxPatch  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
OUT = os.path.join(HERE, "..", "img", "pipeline.png")

# (title, folder, what it holds / the strategies to choose from)
STAGES = [
    ("scene", "scene/", "protobuf text or bus message\n-> SceneSetup, --set overrides"),
    ("setup", "setup/", "SceneSetup, NumericsConfig,\nmethod presets, validate()"),
    ("particles", "particles/", "ParticleSet (flat arrays),\nlattice, field table, count estimate"),
    ("neighbors", "neighbors/", "cell grid -> Verlet CSR list,\npair geometry"),
    ("operators", "operators/", "kernels, n, Laplacian, divergence;\ngradient: MPS | symmetric"),
    ("surface", "surface/", "detector: density threshold |\ndensity and distribution; spray"),
    ("pressure", "pressure/", "source: number density | mixed;\nassembly; solver: PCG | CHOLMOD"),
    ("step", "step/", "time step, prediction, density and\nsurface, pressure, correction, collision"),
    ("run", "run/", "Run (time, outputs), observers,\ndiagnostics"),
    ("observers", "io/ and service/", "VTU/PVD, CSV, run.json,\ndiagnostics.csv, progress, the bus"),
]


def main():
    fig, ax = plt.subplots(figsize=(8.5, 11))
    ax.set_xlim(0, 10)
    ax.set_ylim(0, len(STAGES) * 1.1 + 0.2)
    ax.axis("off")
    top = len(STAGES) * 1.1
    for k, (title, folder, text) in enumerate(STAGES):
        y = top - k * 1.1 - 0.9
        ax.add_patch(FancyBboxPatch((0.3, y), 9.4, 0.8, boxstyle="round,pad=0.02,rounding_size=0.12",
                                    facecolor="#e8f0fa" if k % 2 == 0 else "#f4f8fc", edgecolor="#2b5d8c"))
        ax.text(0.55, y + 0.52, title, fontsize=13, weight="bold", color="#17324d", va="center")
        ax.text(0.55, y + 0.2, folder, fontsize=9.5, family="monospace", color="#555555", va="center")
        ax.text(3.6, y + 0.4, text, fontsize=10, va="center")
        if k + 1 < len(STAGES):
            ax.annotate("", xy=(1.3, y - 0.28), xytext=(1.3, y), arrowprops=dict(arrowstyle="->", color="#2b5d8c"))
    ax.set_title("libsmps: data flows one way, top to bottom", fontsize=13)
    fig.tight_layout()
    fig.savefig(OUT, dpi=110)
    print("wrote", os.path.relpath(OUT))


if __name__ == "__main__":
    main()
