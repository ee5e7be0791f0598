#!/usr/bin/python3
"""Peers for scripts/bench in Debian's Python: SciPy's csgraph and NetworkX.

    python_peers.py scipy-bellman-ford FILE   consistency, Bellman-Ford from a virtual source
    python_peers.py scipy-johnson FILE        all-pairs shortest paths (Johnson)
    python_peers.py networkx-cycle FILE       networkx.negative_edge_cycle

FILE is DIMACS (`p sp N M`, `a U V W`). Prints "consistent" or "inconsistent"; exit 0 or 1.
"""
import sys

import numpy as np


def read_dimacs(path):
    nodes = 0
    with open(path) as f:
        for line in f:
            if line.startswith("p"):
                nodes = int(line.split()[2])
                break
    arcs = np.loadtxt(path, comments=["c", "p", "n"], usecols=(1, 2, 3), dtype=np.int64, ndmin=2)
    return nodes, arcs[:, 0] - 1, arcs[:, 1] - 1, arcs[:, 2]


def csgraph_with_source(nodes, tails, heads, weights, source):
    """A CSR matrix keeping the least weight of parallel arcs (SciPy would add them up)."""
    from scipy.sparse import csr_matrix

    if source:
        extra = np.arange(nodes, dtype=np.int64)
        tails = np.concatenate([tails, np.full(nodes, nodes)])
        heads = np.concatenate([heads, extra])
        weights = np.concatenate([weights, np.zeros(nodes, dtype=np.int64)])
    order = np.lexsort((weights, heads, tails))
    tails, heads, weights = tails[order], heads[order], weights[order]
    first = np.ones(len(tails), dtype=bool)
    first[1:] = (tails[1:] != tails[:-1]) | (heads[1:] != heads[:-1])
    size = nodes + (1 if source else 0)
    return csr_matrix((weights[first].astype(float), (tails[first], heads[first])), shape=(size, size))


def main():
    mode, path = sys.argv[1], sys.argv[2]
    nodes, tails, heads, weights = read_dimacs(path)
    if mode == "networkx-cycle":
        import networkx as nx

        g = nx.DiGraph()
        g.add_nodes_from(range(nodes))
        for u, v, w in zip(tails.tolist(), heads.tolist(), weights.tolist()):
            if not g.has_edge(u, v) or g[u][v]["weight"] > w:
                g.add_edge(u, v, weight=w)
        consistent = not nx.negative_edge_cycle(g, weight="weight")
    else:
        from scipy.sparse.csgraph import NegativeCycleError, bellman_ford, johnson

        try:
            if mode == "scipy-bellman-ford":
                bellman_ford(csgraph_with_source(nodes, tails, heads, weights, True), indices=nodes)
            else:
                johnson(csgraph_with_source(nodes, tails, heads, weights, False))
            consistent = True
        except NegativeCycleError:
            consistent = False
    print("consistent" if consistent else "inconsistent")
    return 0 if consistent else 1


if __name__ == "__main__":
    sys.exit(main())
