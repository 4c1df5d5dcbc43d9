#include "GpuPathOptions.h"

#include "hv/core/Json.h"
#include "hv/core/Pipeline.h"

GpuPathOptions::GpuPathOptions() {
  const hv::PipelineOptions fastest = hv::PipelineOptions::fastest(hv::Device::Cuda);
  precision_ = hv::precisionName(fastest.precision);
  channelsLast_ = fastest.channelsLast ? "on" : "off";
  fusedConv_ = fastest.fusedConvolutions ? "on" : "off";
  inFlight_ = fastest.batchesInFlight;
}

void GpuPathOptions::addTo(CLI::App& command) {
  command
      .add_option("--precision", precision_,
                  "CUDA batches: A2J in fp16 (the default; a batch that overflows it reruns in fp32), bf16 or fp32")
      ->check(CLI::IsMember({"fp32", "bf16", "fp16"}));
  command
      .add_option("--graphs", graphs_,
                  "CUDA batches: on runs each batch shape as one captured CUDA graph; auto (the default) turns "
                  "them on in bench, where their one-off set-up is not timed, and off in analyze")
      ->check(CLI::IsMember({"auto", "on", "off"}));
  command
      .add_option("--channels-last", channelsLast_, "CUDA: on (the default) keeps convolution weights in NHWC order")
      ->check(CLI::IsMember({"on", "off"}));
  command
      .add_option("--fused-conv", fusedConv_,
                  "CUDA batches: on folds every batch norm into its convolution and runs convolution, bias, "
                  "residual and ReLU as one cuDNN kernel (the default); off runs the networks' own layers")
      ->check(CLI::IsMember({"on", "off"}));
  command
      .add_option("--in-flight", inFlight_,
                  "CUDA batches: how many run on the GPU at once, each on its own stream with its own graphs and "
                  "memory (default 1); 2 or more fill the GPU's idle time between small batches' kernels")
      ->check(CLI::Range(1, 8));
}

hv::PipelineOptions GpuPathOptions::pipelineOptions(hv::Device device, bool steadyState) const {
  hv::PipelineOptions o;
  o.device = device;
  o.precision = hv::precisionFromName(precision_);
  o.cudaGraphs = graphs_ == "on" || (graphs_ == "auto" && steadyState);
  o.channelsLast = channelsLast_ == "on";
  o.fusedConvolutions = fusedConv_ == "on";
  o.batchesInFlight = inFlight_;
  return o;
}

void GpuPathOptions::describe(hv::Json& out, const hv::Pipeline& pipeline) const {
  out["precision"] = hv::precisionName(pipeline.batchPrecision());
  out["cuda_graphs"] = pipeline.cudaGraphs();
  out["channels_last"] = pipeline.channelsLast();
  out["fused_convolutions"] = pipeline.fusedConvolutions();
  out["batches_in_flight"] = pipeline.batchesInFlight();
}

std::string GpuPathOptions::summary(const hv::Pipeline& pipeline) const {
  return hv::precisionName(pipeline.batchPrecision()) + ", CUDA graphs " + (pipeline.cudaGraphs() ? "on" : "off") +
         ", channels-last " + (pipeline.channelsLast() ? "on" : "off") + ", fused convolutions " +
         (pipeline.fusedConvolutions() ? "on" : "off") + ", " + std::to_string(pipeline.batchesInFlight()) +
         (pipeline.batchesInFlight() == 1 ? " batch" : " batches") + " in flight";
}
