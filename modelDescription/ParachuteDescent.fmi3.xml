<?xml version="1.0" encoding="UTF-8"?>
<!-- What only ParachuteDescent's FMI 3.0 modelDescription has: the names of the event
     indicators, in order (see Parachute.fmi3.xml for why FMI 2.0 cannot name them). -->
<Fmi3Extensions>
  <EventIndicator name="z_touchdown"/>
  <EventIndicator name="z_below"/>
  <EventIndicator name="z_above"/>
  <EventIndicator name="z_trigger"/>
  <EventIndicator name="z_apex"/>
  <EventIndicator name="z_top"/>
  <EventIndicator name="drogue_z_peak"/>
  <EventIndicator name="main_z_peak"/>
</Fmi3Extensions>
