# The experiment matrix of Makefile.pipeline: materials, environments, views
# and the scene sets built from them. A scene is MATERIAL@ENV@VIEW.

# material.NAME := BRDF-STEM [param=value ...]   (BRDF-STEM.brdf in BRDF_DIR)
material.lambert     := lambert
material.blinn-phong := blinn_phong
material.ward-aniso  := ward alpha=0.15 anisotropy=0.8
material.ggx-0.3     := ggx alpha=0.3
material.ggx-0.05    := ggx alpha=0.05
material.disney      := disney
material.ggx-0.1     := ggx alpha=0.1
# Near-delta lobes (stiff set).
material.ggx-1e-3    := ggx alpha=0.001
material.ggx-1e-4    := ggx alpha=0.0001
material.phong-1e5   := phong n=100000
material.ward-1e-3   := ward alpha=0.001 anisotropy=0
# ward.brdf's (alpha, anisotropy) keeps ax / ay within about 5; ward_xy.brdf takes them apart.
material.ward-1e-3x0.5 := ward_xy alpha_x=0.001 alpha_y=0.5

# env.NAME := shipped | blender | generated | directional (generated: gen.NAME is the
# envmap-gen command line; directional: no IBL, the directional mode under light.NAME)
env.sky-sun     := shipped
env.studio      := shipped
env.sunrise     := blender
env.forest      := blender
env.sun-1e8     := generated
env.black       := generated
env.sky-4096    := generated
gen.sun-1e8     := sun-1e8
gen.black       := black
gen.sky-4096    := sky-sun --width 4096
env.sun-dir     := directional
light.sun-dir   := --light-dir 0,1,1 --light-irradiance 3.14159

# view.NAME := brdf-render arguments placing the camera and object.
view.front     :=
view.graze85   := --mesh plane --mesh-tilt 85
view.graze88   := --mesh plane --mesh-tilt 88

# res.NAME (of a material or a view): the image size instead of RES.
# A plane at 85 or 88 degrees is a sliver of the image (2.2 units high; the plane
# cos(tilt) x 1.41): more rows, and background pixels cost no samples.
res.graze85    := 256
res.graze88    := 512
# ref.NAME (of a material, else of a view): how its references are rendered instead of REF_ARGS
# (convolution at definition auto). Every reference, whatever it is, is checked
# against a mis render of another seed (relMSE and a per-pixel z-test). Measured at
# RES=16 on a 128-face sky-sun cube against a 65536-spp mis render (docs/pipeline.md,
# "Near-delta references"):
# - ggx-1e-3: REF_ARGS (bands 0:15 45:40 75:117 85:117; relMSE 2.4e-9, 100% of pixels
#   within 4 standard errors; 7.0 s where 65536-spp mis takes 1.9 s).
# - phong-1e5: REF_ARGS (bands 0:6 45:6 75:6; object relMSE 5.0e-8 against 65536-spp
#   brdf-is at any pass count, since draws are sized for llvmpipe's 16 lanes per loop
#   counter; before, 4 passes lost a quarter of the lobes, see docs/pipeline.md).
# - ggx-1e-4, ward-1e-3, ward-1e-3x0.5: REF_ARGS since the block draw plan
#   (docs/brdf-render.md, "Passes and draws": each llvmpipe lane block walks the texel list on
#   its own, so a texel of large K is split into sub-cell rows only where it is near). At
#   RES=128, FACE=128 sky-sun (loaded machine), against 65536-spp mis of another seed:
#   ggx-1e-4 5548 draws, 589 s (bands 0:145 45:396 75:1168 85:2048, capped), relMSE 5.5e-7
#   (mis variance 3.8e-7), 99.3% of pixels within 4 standard errors (the rest at 41-45
#   degrees, 0.1% low: the 1/4-width rule at the sun's edge); ward-1e-3 177 draws, 31.7 s
#   (0:18 45:49 75:144 85:358), relMSE 8.1e-6 (7.8e-6), 99.99%; ward-1e-3x0.5 (its radius,
#   1.72 rad, keeps the bound's plan) 5461 draws, 327 s, relMSE 1.8e-5 (1.7e-5), 100%.
#   Before: 4.1 M draws (hours), ~391 k (~35 min) and an estimated 25 min, so mis.
# ref.NAME of a view, when its material names none:
# - graze88: REF_ARGS. Definition auto has bands at 88 and 89.5 degrees since this
#   reference was made at definition 4: at 128x128 auto agrees with 65536-spp mis (relMSE
#   1.2e-7, mis variance 3.0e-8, 100% within 4 standard errors; 6.1 s).

# Scene sets. The default set: every default material under every default map.
DEFAULT_MATERIALS := lambert blinn-phong ward-aniso ggx-0.3 ggx-0.05 disney
DEFAULT_ENVS      := sky-sun studio $(if $(wildcard $(BLENDER_WORLDS)/sunrise.exr),sunrise forest)
scenes.default    := $(foreach m,$(DEFAULT_MATERIALS),$(foreach e,$(DEFAULT_ENVS),$(m)@$(e)@front))
# The stiff set: near-delta lobes, grazing views, extreme and degenerate maps.
scenes.stiff      := ggx-1e-3@sky-sun@front phong-1e5@sky-sun@front \
                     ward-1e-3@sky-sun@front ggx-0.1@sky-sun@graze85 ggx-0.1@sky-sun@graze88 \
                     lambert@sun-1e8@front ggx-0.1@sun-1e8@front lambert@black@front \
                     ggx-0.3@sky-4096@front ward-1e-3x0.5@sky-sun@front \
                     ggx-1e-3@sun-dir@front lambert@sun-dir@front \
                     ggx-1e-4@sky-sun@front ggx-1e-4@sun-dir@front
scenes.all        := $(scenes.default) $(scenes.stiff)
# A tiny matrix for CI (make -f Makefile.pipeline smoke).
scenes.smoke      := lambert@studio@front ggx-0.3@studio@front
