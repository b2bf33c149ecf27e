"""Per-message loss models: Bernoulli and Gilbert-Elliott (two-state Markov bursts)."""

from __future__ import annotations

import numpy as np

from fathom.services.link.profile import BernoulliLoss, GilbertElliottLoss, NoLoss


class Lossless:
    def lose(self) -> bool:
        return False


class Bernoulli:
    """Each message is lost independently with probability ``p``."""

    def __init__(self, p: float, rng: np.random.Generator):
        self.p, self.rng = p, rng

    def lose(self) -> bool:
        return self.p > 0.0 and self.rng.random() < self.p


class GilbertElliott:
    """Good/bad channel states; each message first moves the chain one step, then is lost
    with the current state's loss probability. With loss_good = 0 and loss_bad = 1 the
    stationary loss rate is p / (p + r) and bursts last 1 / r messages on average."""

    def __init__(self, p_good_bad: float, p_bad_good: float, loss_good: float, loss_bad: float,
                 rng: np.random.Generator):
        self.p, self.r = p_good_bad, p_bad_good
        self.loss_good, self.loss_bad = loss_good, loss_bad
        self.rng = rng
        self.bad = False

    def lose(self) -> bool:
        u_move, u_loss = self.rng.random(2)
        self.bad = (u_move >= self.r) if self.bad else (u_move < self.p)
        return u_loss < (self.loss_bad if self.bad else self.loss_good)


def make_loss(cfg: NoLoss | BernoulliLoss | GilbertElliottLoss, rng: np.random.Generator):
    if isinstance(cfg, BernoulliLoss):
        return Bernoulli(cfg.p, rng)
    if isinstance(cfg, GilbertElliottLoss):
        p, r = cfg.transitions()
        return GilbertElliott(p, r, cfg.loss_good, cfg.loss_bad, rng)
    return Lossless()
