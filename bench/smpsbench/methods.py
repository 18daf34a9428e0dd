"""The numerical methods compared, as smps-run overrides, and the PPE solvers."""

# Order matters: plots and tables list them so.
METHODS = {
    "MPS": ["numerics.method=MPS"],
    "SMPS": ["numerics.method=SMPS"],
    # The recommended preset (libsmps/src/setup/numerics.cpp, DESCRIPTIONS below).
    "SMPS_PLUS": ["numerics.method=SMPS_PLUS"],
    # One half of SMPS each: the modified quintic kernel (h = 1.2 l0) inside
    # the standard MPS gradient, and the symmetric gradient with MPS's kernel.
    "MPS+kernel": ["numerics.method=MPS", "numerics.gradient_kernel.type=MODIFIED_QUINTIC",
                   "numerics.gradient_kernel.radius=3.6"],
    "SMPS-gradient": ["numerics.method=SMPS", "numerics.gradient_kernel.type=RATIONAL",
                      "numerics.gradient_kernel.radius=2.1"],
    # SMPS with the gradients subtracting p_i instead of the neighbourhood minimum p_i_min.
    "SMPS-own-ref": ["numerics.method=SMPS", "numerics.gradient_reference=REFERENCE_OWN"],
}

DESCRIPTIONS = {
    "MPS": "standard MPS: rational kernel re/r - 1 (re = 2.1 l0), MPS gradient",
    "SMPS": "SMPS: modified quintic kernel (3h = 3.6 l0) and symmetric gradient",
    "SMPS_PLUS": "the recommended preset: SMPS + the mixed PPE source of Tanaka and Masunaga (2010) with the "
                 "corrected divergence (gamma 0.003) + the density projection of Hu and Adams (2007) + Fickian "
                 "shifting (Lind et al. 2012, A = 10, in the fluid's mean frame) + the collision model of "
                 "Koshizuka, Nobe and Oka (1998), acting from 0.9 l0 + the free surface by the neighbourhood's "
                 "centroid (Khayyer, Gotoh and Shao 2009's asymmetry) with the spray guard (Tanaka and Masunaga "
                 "2010's count test), a squeezed fragment (fewer than half the lattice's neighbours, n > n0) kept "
                 "in the pressure equation + the mirrored wall velocity in the viscous term (no slip on the wet face: "
                 "Adami, Hu and Adams 2012) + the viscous Laplacian over the particle's own second moment (the free "
                 "surface's missing neighbours taken out of its normalisation) + hydrostatic dummies in the pressure gradient + the scalar "
                 "gradient's fallback from det ratio 0.8 + the gradient's own pressure as its reference on the "
                 "free surface (the same as the paper's minimum unless negative pressure is kept) + the SPH quintic "
                 "(3 l0) for the source's density term, with the rational kernel's wherever the free surface "
                 "cuts the quintic's support",
    "MPS+kernel": "MPS gradient with the modified quintic kernel (3.6 l0): the kernel half of SMPS",
    "SMPS-gradient": "symmetric gradient with the rational kernel (2.1 l0): the gradient half of SMPS",
    "SMPS-own-ref": "SMPS with the gradient subtracting p_i rather than the neighbourhood minimum p_i_min "
                    "(exact for linear fields, pair forces no longer all repulsive)",
}

SOLVERS = {
    "CHOLMOD": ["numerics.solver=CHOLMOD"],
    "PCG": ["numerics.solver=PCG"],
}

COLORS = {"MPS": "tab:blue", "SMPS": "tab:red", "SMPS_PLUS": "tab:cyan", "MPS+kernel": "tab:green", "SMPS-gradient": "tab:orange",
          "SMPS-own-ref": "tab:purple"}
