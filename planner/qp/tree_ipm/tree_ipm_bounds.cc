#include "planner/qp/tree_ipm/tree_ipm_bounds.h"

#include <algorithm>
#include <type_traits>
#include <utility>

namespace ddp::planner::tree_ipm {

namespace {

// The packs the passes compute with: eight (or four) doubles as K native vectors. The
// passes use P8x1 with AVX-512 and P2x4 on the baseline (SSE2, NEON): a vector wider than
// the target's registers would otherwise be split by the compiler, and its selects (max,
// abs) lane by lane through memory. (An AVX2 variant, P4x2, was measured slower than the
// baseline on this machine — 372 µs against 333 µs for qp m4/N50 — and is not built.) Named members
// rather than an array, so each stays in a register; vector types declared inside each pack rather
// than passed as template arguments, which would drop their alignment (and with it full-width loads
// and stores).
#define DDP_VECTOR(bytes) double __attribute__((vector_size(bytes), aligned(bytes)))
struct [[gnu::may_alias]] P8x1 {
  typedef DDP_VECTOR(64) V;
  static constexpr int kCount = 1;
  V q0;
};
struct [[gnu::may_alias]] P4x1 {
  typedef DDP_VECTOR(32) V;
  static constexpr int kCount = 1;
  V q0;
};
struct [[gnu::may_alias]] P2x2 {
  typedef DDP_VECTOR(16) V;
  static constexpr int kCount = 2;
  V q0, q1;
};
struct [[gnu::may_alias]] P2x4 {
  typedef DDP_VECTOR(16) V;
  static constexpr int kCount = 4;
  V q0, q1, q2, q3;
};
#undef DDP_VECTOR

template <class P>
concept IsPack = requires {
  P::kCount;
};

template <int k, class P>
[[gnu::always_inline]] inline auto& At(P& p) {
  if constexpr (k == 0) {
    return p.q0;
  } else if constexpr (k == 1) {
    return p.q1;
  } else if constexpr (k == 2) {
    return p.q2;
  } else {
    return p.q3;
  }
}

/// r.q_k = f(a.q_k, b.q_k) for every member.
template <class P, class F, int... k>
[[gnu::always_inline]] inline P MapImpl(F f, const P& a, const P& b,
                                        std::integer_sequence<int, k...>) {
  P r;
  ((At<k>(r) = f(At<k>(a), At<k>(b))), ...);
  return r;
}
template <class P, class F>
[[gnu::always_inline]] inline P Map(F f, const P& a, const P& b) {
  return MapImpl(f, a, b, std::make_integer_sequence<int, P::kCount>{});
}

#define DDP_PACK_OPERATOR(op)                                                                      \
  template <IsPack P>                                                                              \
  [[gnu::always_inline]] inline P operator op(const P& a, const P& b) {                            \
    return Map(                                                                                    \
        [](typename P::V x, typename P::V y) __attribute__((always_inline)) { return x op y; }, a, \
        b);                                                                                        \
  }                                                                                                \
  template <IsPack P>                                                                              \
  [[gnu::always_inline]] inline P operator op(const P& a, double b) {                              \
    return Map(                                                                                    \
        [b](typename P::V x, typename P::V) __attribute__((always_inline)) { return x op b; }, a,  \
        a);                                                                                        \
  }                                                                                                \
  template <IsPack P>                                                                              \
  [[gnu::always_inline]] inline P operator op(double a, const P& b) {                              \
    return Map(                                                                                    \
        [a](typename P::V, typename P::V y) __attribute__((always_inline)) { return a op y; }, b,  \
        b);                                                                                        \
  }
DDP_PACK_OPERATOR(+)
DDP_PACK_OPERATOR(-)
DDP_PACK_OPERATOR(*)
DDP_PACK_OPERATOR(/)
#undef DDP_PACK_OPERATOR

template <IsPack P>
[[gnu::always_inline]] inline P operator-(const P& a) {
  return Map(
      [](typename P::V x, typename P::V) __attribute__((always_inline)) { return -x; }, a, a);
}

template <IsPack P>
[[gnu::always_inline]] inline P Max(const P& a, const P& b) {
  return Map(
      [](typename P::V x, typename P::V y) __attribute__((always_inline)) { return x > y ? x : y; },
      a, b);
}

template <IsPack P>
[[gnu::always_inline]] inline P Abs(const P& a) {
  return Map(
      [](typename P::V x, typename P::V)
          __attribute__((always_inline)) { return x < 0.0 ? -x : x; },
      a, a);
}

/// Lane l (0–7) of an eight-lane pack: P8x1 or P2x4.
template <class P>
[[gnu::always_inline]] inline double Lane(const P& a, int l) {
  if constexpr (P::kCount == 1) {
    return a.q0[l];
  } else {
    const int k = l / 2, j = l % 2;
    return k == 0 ? a.q0[j] : k == 1 ? a.q1[j] : k == 2 ? a.q2[j] : a.q3[j];
  }
}

/// Largest lane (every variant sees the same lanes, and max does not depend on order).
template <class P>
[[gnu::always_inline]] inline double MaxLane(const P& a) {
  double r = Lane(a, 0);
  for (int l = 1; l < 8; ++l) r = std::max(r, Lane(a, l));
  return r;
}

/// Sum of the eight lanes in one fixed order, so every variant gives the same bits.
template <class P>
[[gnu::always_inline]] inline double SumLanes(const P& a) {
  return ((Lane(a, 0) + Lane(a, 4)) + (Lane(a, 1) + Lane(a, 5))) +
         ((Lane(a, 2) + Lane(a, 6)) + (Lane(a, 3) + Lane(a, 7)));
}

/// Y for both sides: lanes 0–3 and 4–7 are the same coordinates.
template <class S, class C>
[[gnu::always_inline]] inline S ExpandTo(const C& c) {
  if constexpr (std::is_same_v<S, P8x1>) {
    return {__builtin_shufflevector(c.q0, c.q0, 0, 1, 2, 3, 0, 1, 2, 3)};
  } else {
    return {c.q0, c.q1, c.q0, c.q1};
  }
}

/// A coordinate quantity in the lower-bound lanes, zero in the upper ones.
template <class S, class C>
[[gnu::always_inline]] inline S WidenTo(const C& c) {
  if constexpr (std::is_same_v<S, P8x1>) {
    const typename C::V zero = {};
    return {__builtin_shufflevector(c.q0, zero, 0, 1, 2, 3, 4, 5, 6, 7)};
  } else {
    return {c.q0, c.q1, typename C::V{}, typename C::V{}};
  }
}

/// The two sides' contributions to each coordinate.
[[gnu::always_inline]] inline P4x1 Collapse(const P8x1& s) {
  return {__builtin_shufflevector(s.q0, s.q0, 0, 1, 2, 3) +
          __builtin_shufflevector(s.q0, s.q0, 4, 5, 6, 7)};
}
[[gnu::always_inline]] inline P2x2 Collapse(const P2x4& s) { return {s.q0 + s.q2, s.q1 + s.q3}; }

// Every member of NodeBounds is a Lanes8 or Lanes4, each aligned to its size, so a pack
// read from one is as aligned as the pack requires.
static_assert(alignof(NodeBounds) == 64 && sizeof(NodeBounds) % 64 == 0);

/// Loads and stores between the node's storage and a variant's packs: the same bytes
/// through a may_alias type, so they compile to aligned full-width moves (a memcpy would be
/// split into 16-byte pieces and stall the wide load that reads them back).
template <class P, class T>
[[gnu::always_inline]] inline P Get(const T& x) {
  static_assert(sizeof(P) == sizeof(T));
  return *reinterpret_cast<const P*>(&x);
}
template <class T, class P>
[[gnu::always_inline]] inline void Put(T& x, const P& v) {
  static_assert(sizeof(P) == sizeof(T));
  *reinterpret_cast<P*>(&x) = v;
}

// The kernels read everything a node needs first and write last: their stores go through a
// may_alias type, so a load after a store could not be moved before it.
template <class S, class C>
[[gnu::always_inline]] inline BoundSums ResidualKernel(NodeBounds* nodes, int count, double alpha,
                                                       double rho) {
  S comp = {}, primal = {}, scale = {};
  for (int i = count - 1; i >= 0; --i) {
    NodeBounds& node = nodes[i];
    const C y = Get<C>(node.y) + alpha * Get<C>(node.dy);
    const S w = Get<S>(node.w) + alpha * Get<S>(node.dw);
    const S z = Get<S>(node.z) + alpha * Get<S>(node.dz);
    const S e = Get<S>(node.e) + alpha * Get<S>(node.de);
    const S f = Get<S>(node.f) + alpha * Get<S>(node.df);
    const S mask = Get<S>(node.mask), sign = Get<S>(node.sign), bound = Get<S>(node.bound);
    const C cost_diag = Get<C>(node.cost_diag), cost_lin = Get<C>(node.cost_lin);

    const S rc = sign * (ExpandTo<S>(y) - bound) + mask * (e - w);
    const S rf = mask * (rho - z - f);
    const C net = Collapse(sign * z);
    const C grad = cost_diag * y + cost_lin - net;
    comp = comp + mask * (w * z + e * f);
    primal = Max(primal, Max(Abs(rc), Abs(rf) / rho));
    scale = Max(scale, WidenTo<S>(Abs(net)));
    // three divisions per bound instead of five: 1/w and 1/z from 1/(wz), 1/e and 1/f
    // from 1/(ef)
    const S inv_wz = 1.0 / (w * z);
    const S inv_ef = 1.0 / (e * f);
    const S inv_z = w * inv_wz, inv_f = e * inv_ef;
    // the eliminated pair (w, e) acts on Y like two springs in series
    const S cond = mask / (e * inv_f + w * inv_z);
    // predictor (complementarity target 0): rhs = −rc + (ef + e·rf)/f − wz/z
    const S rhs = e * (1.0 + rf * inv_f) - w - rc;

    Put(node.y, y);
    Put(node.w, w);
    Put(node.z, z);
    Put(node.e, e);
    Put(node.f, f);
    Put(node.rc, rc);
    Put(node.rf, rf);
    Put(node.grad, grad);
    Put(node.inv_w, z * inv_wz);
    Put(node.inv_z, inv_z);
    Put(node.inv_e, f * inv_ef);
    Put(node.inv_f, inv_f);
    Put(node.cond, cond);
    Put(node.hdiag, cost_diag + Collapse(cond));
    Put(node.rhs, rhs);
    Put(node.lin, grad - Collapse(sign * cond * rhs));
  }
  return {SumLanes(comp), MaxLane(primal), MaxLane(scale)};
}

template <class S, class C>
[[gnu::always_inline]] inline void CorrectorKernel(NodeBounds* nodes, int count, double alpha_aff,
                                                   double target_mu) {
  for (int i = count - 1; i >= 0; --i) {
    NodeBounds& node = nodes[i];
    const S w = Get<S>(node.w), z = Get<S>(node.z), e = Get<S>(node.e), f = Get<S>(node.f);
    const S cwz = Get<S>(node.cwz), cef = Get<S>(node.cef), rf = Get<S>(node.rf);
    const S inv_f = Get<S>(node.inv_f), inv_z = Get<S>(node.inv_z), rc = Get<S>(node.rc);
    const S sign = Get<S>(node.sign), cond = Get<S>(node.cond);
    const C grad = Get<C>(node.grad);

    const S rwz = w * z + alpha_aff * cwz - target_mu;
    const S ref = e * f + alpha_aff * cef - target_mu;
    const S rhs = (ref + e * rf) * inv_f - rwz * inv_z - rc;

    Put(node.rhs, rhs);
    Put(node.lin, grad - Collapse(sign * cond * rhs));
  }
}

template <class S, class C>
[[gnu::always_inline]] inline StepSums RecoverKernel(NodeBounds* nodes, int count, bool corrector,
                                                     double alpha_aff, double target_mu) {
  S ratio = {}, c2 = {};
  for (int i = 0; i < count; ++i) {
    NodeBounds& node = nodes[i];
    const S w = Get<S>(node.w), z = Get<S>(node.z), e = Get<S>(node.e), f = Get<S>(node.f);
    const S mask = Get<S>(node.mask), sign = Get<S>(node.sign), cond = Get<S>(node.cond);
    const S rhs = Get<S>(node.rhs), rf = Get<S>(node.rf);
    const S inv_w = Get<S>(node.inv_w), inv_z = Get<S>(node.inv_z);
    const S inv_e = Get<S>(node.inv_e), inv_f = Get<S>(node.inv_f);
    const C dy = Get<C>(node.dy);
    S rwz = w * z, ref = e * f;
    if (corrector) {
      rwz = rwz + (alpha_aff * Get<S>(node.cwz) - target_mu);
      ref = ref + (alpha_aff * Get<S>(node.cef) - target_mu);
    }

    const S dz = cond * (rhs - sign * ExpandTo<S>(dy));
    const S df = rf - dz;
    const S dw = -mask * (rwz + w * dz) * inv_z;
    const S de = -mask * (ref + e * df) * inv_f;
    ratio = Max(Max(ratio, Max(-dw * inv_w, -dz * inv_z)), Max(-de * inv_e, -df * inv_f));

    Put(node.dz, dz);
    Put(node.df, df);
    Put(node.dw, dw);
    Put(node.de, de);
    if (!corrector) {
      // the affine step solves z·dw + w·dz = −wz exactly, so only the α² term is needed
      const S cwz = dw * dz, cef = de * df;
      Put(node.cwz, cwz);
      Put(node.cef, cef);
      c2 = c2 + (cwz + cef);
    }
  }
  return {MaxLane(ratio), SumLanes(c2)};
}

// One set of entry points per instruction set. The kernels are inlined into each, so each
// is compiled for its own target; neither target enables FMA, so no variant contracts
// a·b + c differently from the other. (`attributes` is an attribute list and S, C are
// template arguments: neither can be parenthesised.)
// NOLINTBEGIN(bugprone-macro-parentheses)
#define DDP_BOUND_VARIANT(suffix, attributes, S, C)                                               \
  attributes BoundSums Residual##suffix(NodeBounds* nodes, int count, double alpha, double rho) { \
    return ResidualKernel<S, C>(nodes, count, alpha, rho);                                        \
  }                                                                                               \
  attributes void Corrector##suffix(NodeBounds* nodes, int count, double alpha_aff,               \
                                    double target_mu) {                                           \
    CorrectorKernel<S, C>(nodes, count, alpha_aff, target_mu);                                    \
  }                                                                                               \
  attributes StepSums Recover##suffix(NodeBounds* nodes, int count, bool corrector,               \
                                      double alpha_aff, double target_mu) {                       \
    return RecoverKernel<S, C>(nodes, count, corrector, alpha_aff, target_mu);                    \
  }
// NOLINTEND(bugprone-macro-parentheses)

DDP_BOUND_VARIANT(Baseline, , P2x4, P2x2)
#if defined(__x86_64__) && defined(__GNUC__)
#define DDP_HAVE_X86_VARIANTS 1
DDP_BOUND_VARIANT(Avx512, __attribute__((target("avx512f"))), P8x1, P4x1)
#endif
#undef DDP_BOUND_VARIANT

}  // namespace

BoundPasses SelectBoundPasses(int max_lanes) {
#if defined(DDP_HAVE_X86_VARIANTS)
  __builtin_cpu_init();
  if (max_lanes >= 8 && __builtin_cpu_supports("avx512f")) {
    return {"avx512f", 8, ResidualAvx512, CorrectorAvx512, RecoverAvx512};
  }
#else
  (void)max_lanes;
#endif
  return {"baseline", 2, ResidualBaseline, CorrectorBaseline, RecoverBaseline};
}

}  // namespace ddp::planner::tree_ipm
