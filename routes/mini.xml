<?xml version='1.0' encoding='UTF-8'?>
<routes>
   <route id="0" town="Town01">
      <waypoint pitch="0.0" roll="0.0" x="205.500" y="201.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="123.500" y="201.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="96.500" y="201.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="13.500" y="201.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="-1.750" y="186.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="-1.750" y="114.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="14.500" y="98.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="95.500" y="98.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="108.250" y="85.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="108.250" y="22.500" yaw="-90.000" z="0.0" />
      <weather id="SoftRainDawn" cloudiness="90.000000" precipitation="15.000000" precipitation_deposits="50.000000" wind_intensity="0.350000" sun_azimuth_angle="225.000000" sun_altitude_angle="5.000000" fog_density="0.000000" fog_distance="0.000000" fog_falloff="0.000000" wetness="0.000000" />
   </route>
   <route id="1" town="Town02">
      <waypoint pitch="0.0" roll="0.0" x="238.250" y="60.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="238.250" y="13.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="226.500" y="1.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="174.500" y="1.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="145.500" y="1.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="93.500" y="1.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="66.500" y="1.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="13.500" y="1.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="1.750" y="13.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="1.750" y="60.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="1.750" y="89.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="1.750" y="136.500" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="13.500" y="148.250" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="57.500" y="148.250" yaw="0.000" z="0.0" />
      <weather id="SoftRainNight" cloudiness="90.000000" precipitation="15.000000" precipitation_deposits="50.000000" wind_intensity="0.350000" sun_azimuth_angle="135.000000" sun_altitude_angle="-80.000000" fog_density="0.000000" fog_distance="0.000000" fog_falloff="0.000000" wetness="0.000000" />
   </route>
   <route id="2" town="Town03">
      <waypoint pitch="0.0" roll="0.0" x="345.500" y="331.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="254.500" y="331.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="225.500" y="331.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="138.000" y="331.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="102.000" y="331.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="13.500" y="331.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="-1.750" y="316.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="-1.750" y="242.500" yaw="-90.000" z="0.0" />
      <weather id="CloudyNoon" cloudiness="80.000000" precipitation="0.000000" precipitation_deposits="0.000000" wind_intensity="0.350000" sun_azimuth_angle="135.000000" sun_altitude_angle="75.000000" fog_density="0.000000" fog_distance="0.000000" fog_falloff="0.000000" wetness="0.000000" />
   </route>
   <route id="3" town="Town04">
      <waypoint pitch="0.0" roll="0.0" x="866.000" y="301.875" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="611.250" y="301.875" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="598.250" y="288.750" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="598.250" y="213.500" yaw="-90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="586.500" y="201.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="469.250" y="201.750" yaw="180.000" z="0.0" />
      <weather id="MidRainNoon" cloudiness="80.000000" precipitation="30.000000" precipitation_deposits="50.000000" wind_intensity="0.400000" sun_azimuth_angle="90.000000" sun_altitude_angle="75.000000" fog_density="0.000000" fog_distance="0.000000" fog_falloff="0.000000" wetness="0.000000" />
   </route>
   <route id="4" town="Town05">
      <waypoint pitch="0.0" roll="0.0" x="-113.000" y="214.375" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="-34.000" y="218.125" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="1.750" y="254.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="5.250" y="312.000" yaw="90.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="18.000" y="324.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="132.000" y="324.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="168.000" y="324.750" yaw="0.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="274.000" y="324.750" yaw="0.000" z="0.0" />
      <weather id="WetCloudyNoon" cloudiness="90.000000" precipitation="0.000000" precipitation_deposits="50.000000" wind_intensity="0.350000" sun_azimuth_angle="135.000000" sun_altitude_angle="75.000000" fog_density="0.000000" fog_distance="0.000000" fog_falloff="0.000000" wetness="0.000000" />
   </route>
   <route id="5" town="Town06">
      <waypoint pitch="0.0" roll="0.0" x="788.750" y="201.750" yaw="180.000" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="419.250" y="201.750" yaw="180.000" z="0.0" />
      <weather id="HardRainNight" cloudiness="90.000000" precipitation="60.000000" precipitation_deposits="100.000000" wind_intensity="1.000000" sun_azimuth_angle="0.000000" sun_altitude_angle="-80.000000" fog_density="0.000000" fog_distance="0.000000" fog_falloff="0.000000" wetness="0.000000" />
   </route>
</routes>