"""The numerical methods compared, as smps-run overrides, and the PPE solvers."""

# Order matters: plots and tables list them so.
METHODS = {
    "MPS": ["numerics.method=MPS"],
    "SMPS": ["numerics.method=SMPS"],
    # One half of SMPS each: the modified quintic kernel (h = 1.2 l0) inside
    # the standard MPS gradient, and the symmetric gradient with MPS's kernel.
    "MPS+kernel": ["numerics.method=MPS", "numerics.gradient_kernel.type=MODIFIED_QUINTIC",
                   "numerics.gradient_kernel.radius=3.6"],
    "SMPS-gradient": ["numerics.method=SMPS", "numerics.gradient_kernel.type=RATIONAL",
                      "numerics.gradient_kernel.radius=2.1"],
}

DESCRIPTIONS = {
    "MPS": "standard MPS: rational kernel re/r - 1 (re = 2.1 l0), MPS gradient",
    "SMPS": "SMPS: modified quintic kernel (3h = 3.6 l0) and symmetric gradient",
    "MPS+kernel": "MPS gradient with the modified quintic kernel (3.6 l0): the kernel half of SMPS",
    "SMPS-gradient": "symmetric gradient with the rational kernel (2.1 l0): the gradient half of SMPS",
}

SOLVERS = {
    "CHOLMOD": ["numerics.solver=CHOLMOD"],
    "PCG": ["numerics.solver=PCG"],
}

COLORS = {"MPS": "tab:blue", "SMPS": "tab:red", "MPS+kernel": "tab:green", "SMPS-gradient": "tab:orange"}
