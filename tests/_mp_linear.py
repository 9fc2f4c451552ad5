"""A high-precision reference for the tests: ``C (s I - A)^-1 B + D + s E`` in mpmath.

Independent of the package: the float64 matrices are taken as exact (each
double converts to mpmath without rounding) and ``s I - A`` is solved by
Gaussian elimination with partial pivoting in mpmath arithmetic at the
stated number of digits (plus the 10 guard bits ``mpmath.lu_solve`` adds),
one elimination per diagonal block of A's own sparsity pattern (its
connected components: exact, the entries between blocks are zero) for all
the input columns that reach the block at once. The elimination works on
plain lists of mpmath numbers and skips the exact zeros of the sparse
matrices, which makes it several times faster than ``mpmath.lu_solve`` on
an ``mpmath.matrix`` (whose element access dominates at these sizes).
"""

from __future__ import annotations

import mpmath
import numpy as np
from scipy.sparse import csr_matrix
from scipy.sparse.csgraph import connected_components


def mp_solve(M, R):
    """X with ``M X = R``, Gaussian elimination with partial pivoting (by modulus).

    Parameters
    ----------
    M : list of list
        The n x n matrix, mpmath numbers (it is overwritten).
    R : list of list
        The n x k right-hand sides, mpmath numbers (copied).

    Returns
    -------
    list of list
        The n x k solution, in the current mpmath precision.
    """
    n, k = len(M), len(R[0])
    rows = [M[i] + list(R[i]) for i in range(n)]  # the augmented matrix
    for j in range(n):
        p = max(range(j, n), key=lambda i: abs(rows[i][j]))
        if not rows[p][j]:
            raise ZeroDivisionError("singular matrix")
        rows[j], rows[p] = rows[p], rows[j]
        piv = rows[j]
        inv = 1 / piv[j]
        cols = [c for c in range(j + 1, n + k) if piv[c]]  # the pivot row's nonzeros
        for i in range(j + 1, n):
            row = rows[i]
            if not row[j]:
                continue  # nothing to eliminate (exact zero)
            f = row[j] * inv
            for c in cols:
                row[c] -= f * piv[c]
    X = [[None] * k for _ in range(n)]
    for i in range(n - 1, -1, -1):
        row = rows[i]
        for c in range(k):
            acc = row[n + c]
            for m in range(i + 1, n):
                if row[m]:
                    acc -= row[m] * X[m][c]
            X[i][c] = acc / row[i]
    return X


def mp_response(A, B, C, D, E, omega, dps):
    """``C (j w I - A)^-1 B + D + j w E`` at ``dps`` digits, shape (p, m, nf), complex128.

    Parameters
    ----------
    A, B, C, D, E : numpy.ndarray
        The realization (n x n, n x m, p x n, p x m, p x m), float64.
    omega : array_like
        Angular frequencies [rad/s].
    dps : int
        Decimal digits of the arithmetic.

    Returns
    -------
    numpy.ndarray
        The response rounded to complex128.
    """
    A, B, C, D, E = (np.asarray(x, float) for x in (A, B, C, D, E))
    n, m, p = A.shape[0], B.shape[1], C.shape[0]
    omega = np.atleast_1d(np.asarray(omega, float))
    ncomp, labels = connected_components(csr_matrix((A != 0) | (A.T != 0)), directed=False)
    out = np.empty((p, m, omega.size), complex)
    with mpmath.workdps(dps):
        zero = mpmath.mpf(0)
        blocks = []
        for c in range(ncomp):
            idx = np.flatnonzero(labels == c)
            cols = [j for j in range(m) if np.any(B[idx, j])]
            if cols:  # a block no input reaches stays at rest (exact zeros)
                blocks.append((idx, cols,
                               [[mpmath.mpf(float(A[i, q])) for q in idx] for i in idx],
                               [[mpmath.mpf(float(B[i, j])) for j in cols] for i in idx]))
        Cnz = [[(q, mpmath.mpf(float(C[o, q]))) for q in np.flatnonzero(C[o])] for o in range(p)]
        for f, w in enumerate(omega):
            s = mpmath.mpc(0, float(w))
            X = [[zero] * m for _ in range(n)]
            for idx, cols, Ab, Bb in blocks:
                nb = len(idx)
                M = [[(s - Ab[a][b]) if a == b else -Ab[a][b] for b in range(nb)]
                     for a in range(nb)]
                with mpmath.extraprec(10):
                    Xb = mp_solve(M, Bb)
                for a, i in enumerate(idx):
                    for c, j in enumerate(cols):
                        X[i][j] = Xb[a][c]
            for o in range(p):
                for j in range(m):
                    acc = mpmath.mpf(float(D[o, j])) + s * mpmath.mpf(float(E[o, j]))
                    for q, cq in Cnz[o]:
                        acc += cq * X[q][j]
                    out[o, j, f] = complex(acc)
    return out
