cmake_minimum_required(VERSION 3.16)
project(locale_msgs)

find_package(catkin REQUIRED COMPONENTS message_generation std_msgs actionlib_msgs)

add_message_files(FILES SensorStatus.msg MapperStatus.msg BumperState.msg LocaleNode.msg LocaleEdge.msg
  LocaleGraph.msg LocaleBelief.msg)
add_service_files(FILES SaveLocaleMaps.srv ConfigureSensors.srv SetDoor.srv GetLocaleFeatures.srv AddLocale.srv
  EditLocale.srv QueryLocale.srv RecogniseLocale.srv PlanRoute.srv ExploreLocale.srv SetPose.srv StartTeaching.srv
  TeachLocale.srv)
add_action_files(FILES Deliver.action)
generate_messages(DEPENDENCIES std_msgs actionlib_msgs)

catkin_package(CATKIN_DEPENDS message_runtime std_msgs actionlib_msgs)
