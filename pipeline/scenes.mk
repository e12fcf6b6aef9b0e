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
# ref.NAME (of a material): how its references are rendered instead of REF_ARGS.
# Near-delta lobes: convolution at auto definition sums K x K sub-cells of every
# texel (K = 23 to 81: about 500 s for 376 pixels at a 32-face cube here), so
# their reference is a long mis render (unbiased; brdf sampling finds the lobe),
# checked like every reference against a mis render of another seed.
ref.ggx-1e-3   := --mode mis --samples 65536
ref.ggx-1e-4   := --mode mis --samples 65536
ref.phong-1e5  := --mode mis --samples 65536
ref.ward-1e-3  := --mode mis --samples 65536
ref.ward-1e-3x0.5 := --mode mis --samples 65536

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
