#!/usr/bin/env python3
"""Writes the spec of an n-link hanging chain, the scaling benchmark's family.

Absolute link angles th1..thn, point masses m_i at the ends of massless links
of length l_i, joint 1 passive, joints 2..n driven by tau_j (acting +1 on link
j and -1 on link j-1). Design: M_d = M, J2 solved, V_d = V + kp/2 sum of the
squared relative angles (G_perp = [1 ... 1] makes the potential PDE telescope),
viscous friction on every link as the uncertainty. Usage:

    python3 bench/nlink_spec.py N > nlinkN.toml        (N >= 2)
"""
import sys


def chain(n):
    links = range(1, n + 1)
    below = {i: "(" + " + ".join(f"m{k}" for k in range(i, n + 1)) + ")" for i in links}

    def inertia(i, j):
        if i == j:
            return f"{below[i]}*l{i}^2"
        return f"{below[max(i, j)]}*l{i}*l{j}*cos(th{i} - th{j})"

    def matrix(rows):
        return "[" + ",\n     ".join("[" + ", ".join(f'"{e}"' for e in r) + "]" for r in rows) + "]"

    M = [[inertia(i, j) for j in links] for i in links]
    V = " - ".join(f"g*{below[i]}*l{i}*cos(th{i})" for i in links)
    G = [["1" if i == j else "-1" if i == j - 1 else "0" for j in range(2, n + 1)] for i in links]
    relative = " + ".join(f"(th{j} - th{j - 1})^2" for j in range(2, n + 1))
    lines = [f'name = "nlink{n}"', f'title = "{n}-link hanging chain"',
             "momenta = [" + ", ".join(f'"p{i}"' for i in links) + "]", ""]
    for i in links:
        lines += ["[[coordinates]]", f'name = "th{i}"', 'unit = "rad"', "domain = [-1.5, 1.5]", ""]
    for i in links:
        for name, value in ((f"m{i}", 1), (f"l{i}", 0.5)):
            lines += ["[[parameters]]", f'name = "{name}"', f"value = {value}", "positive = true", ""]
    lines += ["[[parameters]]", 'name = "g"', "value = 9.81", "positive = true", ""]
    for j in range(2, n + 1):
        lines += ["[[inputs]]", f'name = "tau{j}"', ""]
    lines += ["[[gains]]", 'name = "kp"', "value = 5", "", "[[gains]]", 'name = "kv"', "value = 1", ""]
    lines += ["[model]", f"M = {matrix(M)}", f'V = "-{V}"', f"G = {matrix(G)}", ""]
    Kv = [["kv" if i == j else "0" for j in range(n - 1)] for i in range(n - 1)]
    lines += ["[design]", f"M_d = {matrix(M)}", f'V_d = "-{V} + kp/2*({relative})"', 'J2 = "solve"',
              f"Kv = {matrix(Kv)}", "q_star = [" + ", ".join('"0"' for _ in links) + "]", ""]
    Phi = [[f"th{i}_dot" if i == j else "0" for j in links] for i in links]
    lines += ["[uncertainty]", "parameters = [" + ", ".join(f'"b{i}"' for i in links) + "]",
              f"Phi = {matrix(Phi)}", "gamma = [" + ", ".join("0.1" for _ in links) + "]",
              'law = "paper"', ""]
    lines += ["[[scenarios]]", 'name = "swing"', "t_end = 20",
              "q0 = [" + ", ".join("0.3" if i == 1 else "0" for i in links) + "]",
              "beta_hat0 = [" + ", ".join("0" for _ in links) + "]",
              "beta_true = [" + ", ".join("0.05" for _ in links) + "]"]
    return "\n".join(lines) + "\n"


if __name__ == "__main__":
    if len(sys.argv) != 2 or not sys.argv[1].isdigit() or int(sys.argv[1]) < 2:
        sys.exit(__doc__)
    sys.stdout.write(chain(int(sys.argv[1])))
