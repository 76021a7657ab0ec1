# cross_flags.sh — sourced by scripts/cross.sh and scripts/pil.sh: the one set
# of Cortex-M4F compiler flags, so that the PIL image (make pil) is built
# exactly as the cross build of the core archive it links (make cross).
# shellcheck shell=bash disable=SC2034
XCC=arm-none-eabi-gcc
ARCH=(-mcpu=cortex-m4 -mthumb -mfpu=fpv4-sp-d16 -mfloat-abi=hard)
OPT=(-O2 -ffunction-sections -fdata-sections -fstack-usage -fcallgraph-info=su)
WARN_FW=(-Wall -Wextra -Werror -pedantic -Wconversion -Wsign-conversion -Wdouble-promotion
         -Wswitch-enum -Wfloat-equal -Wshadow -Wundef)
FW_INC=(-Ifirmware/include -Ifirmware/core -Ifirmware/locomotion -Ican_db/generated)
FW_FLAGS=(-std=c11 "${ARCH[@]}" "${OPT[@]}" "${WARN_FW[@]}" "${FW_INC[@]}")
# cantools output: -Werror, without the firmware-only extra warnings, as in
# the host build (Makefile GEN_CFLAGS, DEVIATIONS.md D-GEN).
GEN_FLAGS=(-std=c11 "${ARCH[@]}" "${OPT[@]}" -Wall -Wextra -Werror -Ican_db/generated)
