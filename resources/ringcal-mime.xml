<?xml version="1.0" encoding="UTF-8"?>
<!-- A saved workbench session (.ringcal: JSON, "format": "ringcal-session/1"), so a file manager
     opens it with ringcal-gui. -->
<mime-info xmlns="http://www.freedesktop.org/standards/shared-mime-info">
  <mime-type type="application/x-ringcal-session">
    <comment>ringcal calibration session</comment>
    <sub-class-of type="application/json"/>
    <glob pattern="*.ringcal"/>
    <icon name="ringcal"/>
  </mime-type>
</mime-info>
