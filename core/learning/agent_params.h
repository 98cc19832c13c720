#pragma once

namespace acrl {

/// Step sizes and trace decays of Algorithm 1 (Mathewson & Pilarski 2017, after Pilarski et al.
/// 2011) as the paper gives them (docs/design.md, "Parameters"): the one place the learner's
/// defaults are written. The step sizes are numerators: the agent uses alpha / m, with m the
/// number of features active in every state.
struct AgentParams {
  double alphaV = 0.1;       ///< critic: alpha_v = 0.1 / m
  double alphaMu = 0.01;     ///< actor mean: alpha_mu = 0.01 / m
  double alphaSigma = 0.01;  ///< actor spread: alpha_sigma = 0.01 / m
  double gamma = 0.9;        ///< discount
  double lambdaV = 0.7;      ///< critic trace decay
  double lambdaW = 0.3;      ///< actor trace decay
  double sigmaFloor = 0.01;  ///< lower bound on sigma
  /// Upper bound on sigma: a numerical guard, not part of Algorithm 1. When feedback swamps the
  /// reward (smear near 1) w_sigma can grow until exp() overflows, and an infinite sigma turns
  /// every weight into NaN. Any bound far above the action clip (0.1 rad) leaves the task as is.
  double sigmaCeiling = 1e3;
  /// A feature's trace entry is dropped once |e_v|, |e_mu| and |e_sigma| have all decayed to
  /// this or below. The dense algorithm would go on adding alpha·delta·e·rho^k for ever; the
  /// sum of those is at most alpha·|delta|·threshold/(1 - rho) per dropped entry (about 1e-12
  /// for 1e-9 and the default step sizes). Measured against the dense algorithm over 1000 steps
  /// of the task, the largest weight difference is 5e-12 at 1e-12 (rounding), 4e-12 at 1e-9 and
  /// 3e-11 at 1e-8.
  double traceThreshold = 1e-9;
};

}  // namespace acrl
