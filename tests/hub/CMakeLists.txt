coop_add_test(hub_core_test hub_core_test.cpp LIBS coop::hub)
coop_add_test(hub_config_test config_test.cpp LIBS coop::hub)
