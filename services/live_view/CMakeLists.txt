# live_view: the Foxglove WebSocket server and the built-in page. Its
# protocol, client queues and files are a library so that unit tests
# exercise exactly what the service runs.
find_package(nlohmann_json REQUIRED)
find_package(OpenSSL REQUIRED)
find_path(WEBSOCKETPP_INCLUDE_DIR websocketpp/server.hpp REQUIRED)  # Debian: libwebsocketpp-dev (+ libasio-dev)
find_path(ASIO_INCLUDE_DIR asio.hpp REQUIRED)
find_package(Threads REQUIRED)

add_library(gaitdds_live_view
  src/client_session.cpp
  src/foxglove_protocol.cpp
  src/foxglove_server.cpp
  src/live_view.cpp
  src/live_view_config.cpp
  src/web_files.cpp
  src/websocket_transport.cpp)
# websocketpp 0.8.2 does not compile as C++20; its one user is C++17.
set_source_files_properties(src/websocket_transport.cpp PROPERTIES COMPILE_OPTIONS "-std=c++17")
add_library(gaitdds::live_view ALIAS gaitdds_live_view)
target_include_directories(gaitdds_live_view PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_include_directories(gaitdds_live_view SYSTEM PRIVATE ${WEBSOCKETPP_INCLUDE_DIR} ${ASIO_INCLUDE_DIR})
target_link_libraries(gaitdds_live_view PUBLIC gaitdds::service
  PRIVATE nlohmann_json::nlohmann_json OpenSSL::Crypto Threads::Threads)
gaitdds_set_warnings(gaitdds_live_view)

add_executable(live_view main.cpp)
target_link_libraries(live_view PRIVATE gaitdds::live_view CLI11::CLI11)
gaitdds_set_warnings(live_view)
install(TARGETS live_view RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# The page (its bundle in dist/ exists once scripts/install-deps.sh has built it).
install(FILES web/index.html web/style.css DESTINATION ${CMAKE_INSTALL_DATADIR}/gaitdds/services/live_view/web)
install(DIRECTORY web/dist DESTINATION ${CMAKE_INSTALL_DATADIR}/gaitdds/services/live_view/web OPTIONAL)
