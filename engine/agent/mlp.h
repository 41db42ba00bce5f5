#pragma once
// A multilayer perceptron whose forward and backward passes are written out as GEMMs into
// preallocated LibTorch buffers: no autograd graph, no allocations per update. All parameters
// live in one flat tensor, so Adam and the soft target update are a handful of fused ops.
// Layout and maths follow torch::nn::Linear (weight out x in, y = x W^T + b); tests check the
// gradients against autograd. Like a torch module, a copy shares its parameters.
#include <torch/torch.h>

#include <vector>

namespace seeker {

class Mlp {
public:
    Mlp() = default;
    // Weights drawn as torch::nn::Linear's defaults (uniform +-1/sqrt(fan_in)) from torch's
    // generator; the last layer uniform +-finalInit (DDPG's small output initialisation).
    Mlp(int in, int out, int hiddenLayers, int units, bool tanhOut, double finalInit = 3e-3);

    int inputs() const { return in_; }
    int outputs() const { return out_; }
    int layers() const { return int(W_.size()); }
    torch::Tensor& flat() { return flat_; }
    const torch::Tensor& flat() const { return flat_; }
    const torch::Tensor& weight(int l) const { return W_[size_t(l)]; }
    const torch::Tensor& bias(int l) const { return b_[size_t(l)]; }

    // Activations of one forward pass at one batch size, reused across calls.
    struct Cache {
        int batch = 0;
        std::vector<torch::Tensor> h;  // h[0] = input (borrowed), h[l+1] = output of layer l
        std::vector<torch::Tensor> g;  // gradient buffers, same shapes as h[1..]
        torch::Tensor inputGrad;
    };
    void prepare(Cache& c, int batch) const;

    // Forward pass; returns c.h.back() (batch x out).
    const torch::Tensor& forward(const torch::Tensor& x, Cache& c) const;
    // Parameter gradients in flat()'s layout, with their per-layer views made once.
    struct Grad {
        torch::Tensor flat;
        std::vector<torch::Tensor> W, b;
    };
    Grad makeGrad() const;

    // Backward pass from dL/d(output). Writes dL/dparams into grad (when given) and, when
    // inputCols > 0, dL/d(input[:, inputFrom:inputFrom+inputCols]) into c.inputGrad.
    void backward(Cache& c, const torch::Tensor& gradOut, Grad* grad, int inputFrom = 0, int inputCols = 0) const;

    // The same layout over another flat tensor (for gradients).
    std::vector<torch::Tensor> weightViews(torch::Tensor& flat) const;
    std::vector<torch::Tensor> biasViews(torch::Tensor& flat) const;

private:
    void bindViews();
    int in_ = 0, out_ = 0;
    bool tanhOut_ = false;
    std::vector<int> widths_;  // in, hidden..., out
    torch::Tensor flat_;
    std::vector<torch::Tensor> W_, b_, Wt_;
    std::vector<int64_t> wOff_, bOff_;
};

// Adam over one flat parameter tensor, with PyTorch's update rule and defaults
// (beta1 0.9, beta2 0.999, eps 1e-8, no weight decay).
class FlatAdam {
public:
    FlatAdam() = default;
    FlatAdam(const torch::Tensor& params, double lr);
    void step(torch::Tensor& params, const torch::Tensor& grad);
    torch::Tensor& expAvg() { return m_; }
    torch::Tensor& expAvgSq() { return v_; }
    int64_t steps() const { return t_; }
    void setSteps(int64_t t) { t_ = t; }
    double lr() const { return lr_; }

private:
    double lr_ = 1e-3, beta1_ = 0.9, beta2_ = 0.999, eps_ = 1e-8;
    int64_t t_ = 0;
    torch::Tensor m_, v_, denom_;
};

}  // namespace seeker
