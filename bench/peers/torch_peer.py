"""PyTorch peer: the 3x5x1 tanh/linear net in float64 on one thread, full
batch MSE, started from the shared initial parameters, trained by

  gdx    torch.optim.SGD with momentum 0.9 (dampening 0.9, so the step is
         mc * dX + (1 - mc) * lr * g as in traingdx) and traingdx's adaptive
         rate: lr *= 1.05 after a step that lowered the MSE, a step raising
         it by more than 4 % is undone with lr *= 0.7 and the momentum
         cleared; lr starts at 0.01;
  lbfgs  torch.optim.LBFGS (history 100, strong-Wolfe line search), one
         iteration per step() call.

  /usr/bin/python3 torch_peer.py DIR gdx|lbfgs MAX_CPU_S

Prints "trainer,seed,epoch,cpu_s,mse" (MSE at the top of each epoch).
"""

import sys

import torch

import peer_io


def make_net(w1, b1, w2, b2):
    net = torch.nn.Sequential(torch.nn.Linear(3, 5), torch.nn.Tanh(), torch.nn.Linear(5, 1))
    net = net.double()
    with torch.no_grad():
        net[0].weight.copy_(torch.from_numpy(w1))
        net[0].bias.copy_(torch.from_numpy(b1))
        net[2].weight.copy_(torch.from_numpy(w2))
        net[2].bias.copy_(torch.from_numpy(b2))
    return net


def train_gdx(net, x, y, max_cpu_s):
    lr, lr_inc, lr_dec, max_perf_inc = 0.01, 1.05, 0.7, 1.04
    opt = torch.optim.SGD(net.parameters(), lr=lr, momentum=0.9, dampening=0.9)
    loss_fn = torch.nn.MSELoss()
    trace = []
    start = peer_io.cpu_seconds()
    opt.zero_grad()
    perf = loss_fn(net(x), y)
    perf.backward()
    perf = perf.item()
    epoch = 0
    while True:
        trace.append((epoch, peer_io.cpu_seconds() - start, perf))
        if trace[-1][1] > max_cpu_s:
            return trace
        saved = [p.detach().clone() for p in net.parameters()]
        for g in opt.param_groups:
            g["lr"] = lr
        opt.step()
        opt.zero_grad()
        new = loss_fn(net(x), y)
        new.backward()
        new = new.item()
        if not new / perf <= max_perf_inc:
            with torch.no_grad():
                for p, s in zip(net.parameters(), saved):
                    p.copy_(s)
            opt.state.clear()  # the next step starts without momentum
            lr *= lr_dec
            opt.zero_grad()
            again = loss_fn(net(x), y)
            again.backward()
        else:
            if new < perf:
                lr *= lr_inc
            perf = new
        epoch += 1


def train_lbfgs(net, x, y, max_cpu_s):
    opt = torch.optim.LBFGS(net.parameters(), lr=1.0, max_iter=1, history_size=100,
                            tolerance_grad=0.0, tolerance_change=0.0,
                            line_search_fn="strong_wolfe")
    loss_fn = torch.nn.MSELoss()

    def closure():
        opt.zero_grad()
        loss = loss_fn(net(x), y)
        loss.backward()
        return loss

    trace = []
    start = peer_io.cpu_seconds()
    epoch = 0
    while True:
        spent = peer_io.cpu_seconds() - start
        loss = opt.step(closure).item()  # the MSE this iteration starts from
        trace.append((epoch, spent, loss))
        if spent > max_cpu_s:
            return trace
        epoch += 1


def main():
    directory, trainer, max_cpu_s = sys.argv[1], sys.argv[2], float(sys.argv[3])
    torch.set_num_threads(1)
    x_np, y_np = peer_io.read_train(directory)
    x = torch.from_numpy(x_np)
    y = torch.from_numpy(y_np).reshape(-1, 1)
    peer_io.print_header()
    for seed, w1, b1, w2, b2 in peer_io.read_inits(directory):
        net = make_net(w1, b1, w2, b2)
        run = train_gdx if trainer == "gdx" else train_lbfgs
        peer_io.print_trace(f"torch-{trainer}", seed, run(net, x, y, max_cpu_s))


if __name__ == "__main__":
    main()
