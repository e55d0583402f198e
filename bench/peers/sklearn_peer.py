"""scikit-learn peer: MLPRegressor(hidden_layer_sizes=(5,), activation="tanh",
solver="lbfgs", alpha=0), i.e. the 3x5x1 tanh/linear net, full batch, with
scikit-learn's squared-error loss (MSE / 2, the same minimiser), started from
the shared initial parameters.

MLPRegressor has no per-iteration hook for lbfgs, so the trace comes from
separate fits with max_iter = 1, 2, 3, 5, 8, ... iterations, each from the
same initial parameters: a point is (iterations, CPU seconds of that fit,
MSE after it). The fits stop once one takes more than MAX_CPU_S or stops
before its max_iter (scipy's L-BFGS-B converged).

  /usr/bin/python3 sklearn_peer.py DIR MAX_CPU_S
"""

import sys
import warnings

import numpy as np
from sklearn.exceptions import ConvergenceWarning
from sklearn.neural_network import MLPRegressor

import peer_io


def fit_from(x, y, init, iterations):
    """A fit of `iterations` lbfgs iterations from `init`; (cpu_s, mse)."""
    _, w1, b1, w2, b2 = init
    m = MLPRegressor(hidden_layer_sizes=(5,), activation="tanh", solver="lbfgs", alpha=0.0,
                     max_iter=1, tol=0.0, max_fun=10**9, warm_start=True)
    m.fit(x[:10], y[:10])  # sets up the attributes; the weights are replaced next
    m.coefs_ = [w1.T.copy(), w2.T.copy()]  # scikit-learn stores W as inputs x outputs
    m.intercepts_ = [b1.copy(), b2.copy()]
    m.max_iter = iterations
    start = peer_io.cpu_seconds()
    m.fit(x, y)
    spent = peer_io.cpu_seconds() - start
    return spent, float(np.mean((m.predict(x) - y) ** 2)), m.n_iter_


def main():
    directory, max_cpu_s = sys.argv[1], float(sys.argv[2])
    warnings.simplefilter("ignore", ConvergenceWarning)
    x, y = peer_io.read_train(directory)
    peer_io.print_header()
    for init in peer_io.read_inits(directory):
        seed = init[0]
        trace = [(0, 0.0, float(np.mean((peer_io.forward(x, init) - y) ** 2)))]
        iterations, previous = 1, 0
        while True:
            spent, mse, done = fit_from(x, y, init, iterations)
            trace.append((done, spent, mse))
            if spent > max_cpu_s or done < iterations:  # out of time, or converged
                break
            iterations, previous = max(iterations + 1, iterations + previous), iterations
        peer_io.print_trace("sklearn-lbfgs", seed, trace)


if __name__ == "__main__":
    main()
