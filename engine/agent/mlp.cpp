#include "agent/mlp.h"

#include <cmath>

namespace seeker {

Mlp::Mlp(int in, int out, int hiddenLayers, int units, bool tanhOut, double finalInit) : in_(in), out_(out), tanhOut_(tanhOut) {
    widths_.push_back(in);
    for (int k = 0; k < hiddenLayers; ++k) widths_.push_back(units);
    widths_.push_back(out);
    int64_t total = 0;
    for (size_t l = 0; l + 1 < widths_.size(); ++l) {
        wOff_.push_back(total);
        total += int64_t(widths_[l + 1]) * widths_[l];
        bOff_.push_back(total);
        total += widths_[l + 1];
    }
    flat_ = torch::empty({total});
    bindViews();
    torch::NoGradGuard ng;
    for (size_t l = 0; l < W_.size(); ++l) {
        const bool last = l + 1 == W_.size();
        const double bound = last ? finalInit : 1.0 / std::sqrt(double(widths_[l]));
        W_[l].uniform_(-bound, bound);
        b_[l].uniform_(-bound, bound);
    }
}

void Mlp::bindViews() {
    W_ = weightViews(flat_);
    b_ = biasViews(flat_);
    Wt_.clear();
    for (const auto& w : W_) Wt_.push_back(w.t());
}

Mlp::Grad Mlp::makeGrad() const {
    Grad g;
    g.flat = torch::zeros_like(flat_);
    g.W = weightViews(g.flat);
    g.b = biasViews(g.flat);
    return g;
}

std::vector<torch::Tensor> Mlp::weightViews(torch::Tensor& flat) const {
    std::vector<torch::Tensor> w;
    for (size_t l = 0; l < wOff_.size(); ++l)
        w.push_back(flat.narrow(0, wOff_[l], int64_t(widths_[l + 1]) * widths_[l]).view({widths_[l + 1], widths_[l]}));
    return w;
}

std::vector<torch::Tensor> Mlp::biasViews(torch::Tensor& flat) const {
    std::vector<torch::Tensor> b;
    for (size_t l = 0; l < bOff_.size(); ++l) b.push_back(flat.narrow(0, bOff_[l], widths_[l + 1]));
    return b;
}

void Mlp::prepare(Cache& c, int batch) const {
    if (c.batch == batch && c.h.size() == widths_.size()) return;
    c.batch = batch;
    c.h.assign(widths_.size(), torch::Tensor());
    c.g.assign(widths_.size(), torch::Tensor());
    for (size_t l = 1; l < widths_.size(); ++l) {
        c.h[l] = torch::empty({batch, widths_[l]});
        c.g[l] = torch::empty({batch, widths_[l]});
    }
}

const torch::Tensor& Mlp::forward(const torch::Tensor& x, Cache& c) const {
    prepare(c, int(x.size(0)));
    c.h[0] = x;
    const size_t n = W_.size();
    for (size_t l = 0; l < n; ++l) {
        at::addmm_out(c.h[l + 1], b_[l], c.h[l], Wt_[l]);
        if (l + 1 < n) c.h[l + 1].relu_();
    }
    if (tanhOut_) c.h[n].tanh_();
    return c.h[n];
}

void Mlp::backward(Cache& c, const torch::Tensor& gradOut, Grad* grad, int inputFrom, int inputCols) const {
    const size_t n = W_.size();
    torch::Tensor& gTop = c.g[n];
    if (tanhOut_)
        at::tanh_backward_out(gTop, gradOut, c.h[n]);
    else
        gTop.copy_(gradOut);
    for (size_t l = n; l-- > 0;) {
        const torch::Tensor& g = c.g[l + 1];
        if (grad) {
            at::mm_out(grad->W[l], g.t(), c.h[l]);
            at::sum_out(grad->b[l], g, {0});
        }
        if (l > 0) {
            at::mm_out(c.g[l], g, W_[l]);
            // ReLU: the gradient passes where the activation was positive.
            at::threshold_backward_out(c.g[l], c.g[l], c.h[l], 0);
        } else if (inputCols > 0) {
            c.inputGrad = at::mm(g, W_[0].narrow(1, inputFrom, inputCols));
        }
    }
}

FlatAdam::FlatAdam(const torch::Tensor& params, double lr) : lr_(lr) {
    m_ = torch::zeros_like(params);
    v_ = torch::zeros_like(params);
    denom_ = torch::empty_like(params);
}

void FlatAdam::step(torch::Tensor& params, const torch::Tensor& grad) {
    ++t_;
    const double bc1 = 1.0 - std::pow(beta1_, double(t_));
    const double bc2 = 1.0 - std::pow(beta2_, double(t_));
    m_.mul_(beta1_).add_(grad, 1.0 - beta1_);
    v_.mul_(beta2_).addcmul_(grad, grad, 1.0 - beta2_);
    at::sqrt_out(denom_, v_);
    denom_.div_(std::sqrt(bc2)).add_(eps_);
    params.addcdiv_(m_, denom_, -lr_ / bc1);
}

}  // namespace seeker
