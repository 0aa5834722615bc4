# ev3sim -- the simulated delivery robot behind the simulated ev3dev2 package: map, floor, body, customers, clock, display.
