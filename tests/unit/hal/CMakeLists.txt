# Tests of the host HAL implementations.
swarmhh_add_cmocka_test(test_hal_fake SOURCES fake/test_hal_fake.c LIBS swarmhh_hal_fake)
