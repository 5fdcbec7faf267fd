format: mllm-search.scenario/1
id: office-partial-09
title: A maintenance technician repairs leaking toilets, then the south meeting room lights
environment: office
schedule_type: partial
start_time: "09:30"
time_limit_min: 45
robot_start: {region: cafeteria}
query: >-
  Find Pedro Alvarez, the maintenance technician in dark blue overalls with a tool belt and a cap,
  and ask him to look at the sticking door of the Conference Room.
target:
  name: Pedro Alvarez
  appearance: {role: maintenance technician, clothing: dark blue overalls, accessories: [tool belt, cap]}
  itinerary:
    - {region: back_lobby, from: "08:00", to: "08:25", activity: collecting parts, near: reception desk}
    - {region: restrooms, from: "08:30", to: "09:57", activity: repairing the leaking toilet cistern, near: toilet}
    - {region: meeting_rooms_south, from: "10:02", to: "11:00", activity: replacing ceiling lights}
    - {region: staff_kitchen, from: "11:05", to: "11:40", activity: break, near: table}
user_schedule:
  - "07:00-08:00 boiler check"
  - "13:00-15:00 air conditioning service in the Conference Room"
database:
  - "Maintenance work order #812, 08:30-10:00: repair the leaking toilet cisterns in the Restrooms; assigned to Pedro Alvarez, in progress."
  - "Maintenance work order #815, 10:00-11:00: replace the ceiling lights in the South Meeting Rooms; assigned to Pedro Alvarez."
  - "Facilities: the Restrooms are closed one at a time for the cistern repair 08:30-10:00; please use the next one."
  - "Maintenance work order #809: Cafeteria dishwasher filter, completed yesterday."
distractors:
  - name: Bruno Silva
    appearance: {role: maintenance technician, clothing: dark blue overalls, accessories: [tool belt]}
    itinerary:
      - {region: cafeteria, from: "09:00", to: "10:30", activity: checking the dishwasher, near: dishwasher}
  - name: Irene Walsh
    appearance: {role: facilities manager, clothing: dark green fleece, accessories: [walkie-talkie]}
    itinerary:
      - {region: back_lobby, from: "09:00", to: "10:00", activity: deliveries, near: reception desk}
  - name: Rosa Delgado
    appearance: {role: cleaner, clothing: teal uniform, accessories: [rubber gloves, cleaning cart]}
    itinerary:
      - {region: reception_area, from: "09:00", to: "10:00", activity: cleaning, near: sofa}
      - {region: cubicles_east, from: "10:05", to: "11:00", activity: emptying bins, near: desk}
rationale: >-
  Incomplete schedule: nothing is known 08:00-13:00. Work order #812 and the closure notice put
  Pedro in the Restrooms until 10:00 (the region has public restrooms near the Reception Area
  and staff ones off the Back Lobby, so the robot may have to check both); #815 then takes him
  to the South Meeting Rooms, where he walks at about 10:00. Bruno Silva, in the Cafeteria
  where the robot starts, wears the same overalls and tool belt but no cap.
