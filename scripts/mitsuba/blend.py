"""`exactblend`: the linear blend (1 - w) bsdf_0 + w bsdf_1 of Mitsuba's
`blendbsdf` (same parameters, same eval and pdf), sampled without the bias
that Mitsuba 3.9's `blendbsdf.sample` has when one child is a delta lobe.

Mitsuba 3.9 (commit bcc10a142, "blendbsdf: fix incorrect sampling
weight") picks a child with probability 1 - w or w and then returns the
one-sample balance estimate ((1 - w) f_0 + w f_1) / ((1 - w) p_0 + w p_1)
at the sampled direction, for every kind of sample. For a delta sample
(a mirror or glass direction) p of that child is a probability, not a
density, and the other child's finite eval and pdf at that single direction
enter the ratio: the delta lobe's contribution is scaled by
((1 - w) R + w f_1/cos...) / ((1 - w) + w p_1) instead of 1. A white mirror
blended half and half with a 0.5 diffuse, in a white furnace, comes out at
about 0.69 instead of 0.75 (test_blend.py measures it). minirt must render
the true mixture, so the reference must too.

This plugin does what the mixture's estimator needs: pick child i with its
weight, and
- for a delta sample keep the child's own weight (the blend weight and the
  selection probability cancel) and report pdf = weight * child pdf;
- for any other sample return ((1 - w) f_0 + w f_1) / ((1 - w) p_0 + w p_1),
  both children evaluated at the sampled direction (delta lobes evaluate to
  0 there), and that mixture pdf, which is what `pdf()` returns, so
  multiple importance sampling with emitter samples stays consistent.

It is a Python plugin: in JIT variants (`llvm_ad_rgb`) it is traced into
the compiled kernel once; in `scalar_rgb` each call runs Python (slow).
"""

import drjit as dr
import mitsuba as mi


def _not(mask):
    return (not mask) if isinstance(mask, bool) else ~mask


class ExactBlend(mi.BSDF):
    def __init__(self, props):
        mi.BSDF.__init__(self, props)
        self.weight = float(props["weight"])
        self.b0 = props["bsdf_0"]
        self.b1 = props["bsdf_1"]
        self.m_components = [self.b0.flags(i) for i in range(self.b0.component_count())] + [
            self.b1.flags(i) for i in range(self.b1.component_count())]
        self.m_flags = self.b0.flags() | self.b1.flags()

    def sample(self, ctx, si, sample1, sample2, active=True):
        w = self.weight
        m1 = active & (sample1 <= w)
        m0 = active & (sample1 > w)
        bs0, r0 = self.b0.sample(ctx, si, (sample1 - w) / (1.0 - w), sample2, m0)
        bs1, r1 = self.b1.sample(ctx, si, sample1 / w, sample2, m1)
        bs = dr.select(m1, bs1, bs0)
        result = dr.select(m1, r1, r0)
        delta = mi.has_flag(bs.sampled_type, mi.BSDFFlags.Delta)
        smooth = active & _not(delta)
        e0, p0 = self.b0.eval_pdf(ctx, si, bs.wo, smooth)
        e1, p1 = self.b1.eval_pdf(ctx, si, bs.wo, smooth)
        pdf_mix = (1.0 - w) * p0 + w * p1
        mixed = ((1.0 - w) * e0 + w * e1) * dr.select(pdf_mix > 0.0, dr.rcp(pdf_mix), 0.0)
        bs.pdf = dr.select(delta, bs.pdf * dr.select(m1, w, 1.0 - w), pdf_mix)
        result = dr.select(delta, result, mixed)
        return bs, dr.select(active, result, 0.0)

    def eval(self, ctx, si, wo, active=True):
        w = self.weight
        return (1.0 - w) * self.b0.eval(ctx, si, wo, active) + w * self.b1.eval(ctx, si, wo, active)

    def pdf(self, ctx, si, wo, active=True):
        w = self.weight
        return (1.0 - w) * self.b0.pdf(ctx, si, wo, active) + w * self.b1.pdf(ctx, si, wo, active)

    def eval_pdf(self, ctx, si, wo, active=True):
        w = self.weight
        e0, p0 = self.b0.eval_pdf(ctx, si, wo, active)
        e1, p1 = self.b1.eval_pdf(ctx, si, wo, active)
        return (1.0 - w) * e0 + w * e1, (1.0 - w) * p0 + w * p1

    def to_string(self):
        return f"ExactBlend[weight={self.weight}, bsdf_0={self.b0}, bsdf_1={self.b1}]"


def register() -> None:
    """Registers `exactblend` for the current variant."""
    mi.register_bsdf("exactblend", lambda props: ExactBlend(props))
