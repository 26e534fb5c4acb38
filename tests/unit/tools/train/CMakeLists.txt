# Unit tests of the host DDQN trainer (tools/train), one per source: the
# MLP's gradient, Adam, the replay memory, the Double DQN step, and the
# quantisation with its integer reference against the firmware's nn/.
swarmhh_add_cmocka_test(test_train_mlp SOURCES test_mlp.cpp LIBS swarmhh_train)
swarmhh_add_cmocka_test(test_train_adam SOURCES test_adam.cpp LIBS swarmhh_train)
swarmhh_add_cmocka_test(test_train_replay SOURCES test_replay.cpp LIBS swarmhh_train)
swarmhh_add_cmocka_test(test_train_ddqn SOURCES test_ddqn.cpp LIBS swarmhh_train)
swarmhh_add_cmocka_test(test_train_quantise SOURCES test_quantise.cpp LIBS swarmhh_train swarmhh_nn)
