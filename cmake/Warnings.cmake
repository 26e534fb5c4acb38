# Warning sets as interface targets. Warnings are errors everywhere;
# firmware/ additionally gets -Wconversion (and -Wdouble-promotion, since the
# Cortex-M4 FPU is single precision and a silent double costs a soft-float call).
add_library(swarmhh_warnings INTERFACE)
target_compile_options(swarmhh_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Werror)

add_library(swarmhh_firmware_warnings INTERFACE)
target_link_libraries(swarmhh_firmware_warnings INTERFACE swarmhh_warnings)
target_compile_options(swarmhh_firmware_warnings INTERFACE -Wconversion -Wdouble-promotion)
