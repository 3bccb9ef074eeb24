# The stack's command-line tools on the PATH (Debian's ROS has no rosrun): each package's lib directory of
# the workspace being sourced (devel or install space).
for _locale_package in locale_classify locale_core locale_delivery locale_features locale_import locale_lab \
    locale_localization locale_manager locale_mapping locale_sim locale_sim_ros locale_teach locale_topology \
    locale_vision locale_world; do
  _locale_dir="$CATKIN_ENV_HOOK_WORKSPACE/lib/$_locale_package"
  if [ -d "$_locale_dir" ]; then
    case ":$PATH:" in
      *":$_locale_dir:"*) ;;
      *) PATH="$_locale_dir:$PATH" ;;
    esac
  fi
done
export PATH
unset _locale_package _locale_dir
