# found by the fuzzer: yaml-cpp 0.7 LoadAll loops forever on a stray comma
  , Side]
