cmake_minimum_required(VERSION 3.10)
project(ekf_dqn_msgs)

find_package(catkin REQUIRED COMPONENTS geometry_msgs message_generation std_msgs)

add_message_files(
  FILES
  EpisodeSummary.msg
  MissionStatus.msg
  People.msg
  PersonState.msg
  PredictedState.msg
  SafetyStatus.msg
  StatePrediction.msg
)

add_service_files(
  FILES
  ResetEpisode.srv
  ResetFilter.srv
)

generate_messages(DEPENDENCIES geometry_msgs std_msgs)

catkin_package(CATKIN_DEPENDS geometry_msgs message_runtime std_msgs)
