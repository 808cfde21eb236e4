// Test stand-in for OMPL 1.7.0's ompl/config.h (used by tests/programs/ompl17_api.sh only).
#ifndef OMPL_CONFIG_
#define OMPL_CONFIG_

#define OMPL_VERSION "1.7.0"
#define OMPL_MAJOR_VERSION 1
#define OMPL_MINOR_VERSION 7
#define OMPL_PATCH_VERSION 0
#define OMPL_VERSION_VALUE (OMPL_MAJOR_VERSION * 1000000 + OMPL_MINOR_VERSION * 1000 + OMPL_PATCH_VERSION)

#define OMPL_EXTENSION_MORSE 0
#define OMPL_EXTENSION_ODE 0
#define OMPL_HAVE_FLANN 0
#define OMPL_HAVE_SPOT 0
#define OMPL_HAVE_NUMPY 0

#endif
