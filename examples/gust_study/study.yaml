# Gust study of examples/gust_study (docs/gust.md): 3 airspeeds x 2 spectra x 4 scale lengths.
# Plant paths are relative to this file; each plant's V comes from its operating point.
plants: [plants/section_v30.yaml, plants/section_v45.yaml, plants/section_v60.yaml]
spectra: [dryden, vonkarman]
scale_lengths: [30, 100, 300, 762]
sigma: 1
outputs: "h,alpha,shear,torque"
method: both
vk_order: 6
