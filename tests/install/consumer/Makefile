# The same consumer built with pkg-config and make instead of find_package (CheckInstall.cmake
# runs it with PKG_CONFIG_PATH=PREFIX/lib/pkgconfig):  make -f .../Makefile OUT=FOLDER
# --static: Penumbra's libraries are static archives by default, so their own dependencies
# (the .pc files' Requires.private and Libs.private) go on the link line too.
PKG_CONFIG ?= pkg-config
CXXFLAGS ?= -O2
OUT ?= .
source := $(dir $(lastword $(MAKEFILE_LIST)))main.cpp

penumbra_cflags := $(shell $(PKG_CONFIG) --cflags penumbra)
penumbra_libs := $(shell $(PKG_CONFIG) --libs --static penumbra)
penumbra_shaders := $(shell $(PKG_CONFIG) --variable=shaderdir penumbra)
ifeq ($(penumbra_libs),)
$(error $(PKG_CONFIG) finds no penumbra.pc (PKG_CONFIG_PATH=$(PKG_CONFIG_PATH)))
endif

$(OUT)/consumer: $(source)
	$(CXX) -std=c++20 $(CXXFLAGS) $(penumbra_cflags) -DSHADERS='"$(penumbra_shaders)"' \
		-o $@ $< $(penumbra_libs)
