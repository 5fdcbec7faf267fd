format: mllm-search.scenario/1
id: office-partial-04
title: An IT technician works through his ticket queue, front desk first
environment: office
schedule_type: partial
start_time: "11:20"
time_limit_min: 45
robot_start: {region: cubicles_west}
query: >-
  Find Sam Okoye, the IT technician in a grey polo shirt with a lanyard and a tool bag, and give
  him the replacement badge printer cartridge.
target:
  name: Sam Okoye
  appearance: {role: IT technician, clothing: grey polo shirt, accessories: [lanyard, tool bag]}
  itinerary:
    - {region: open_cubicles, from: "09:00", to: "10:50", activity: IT desk, near: computer}
    - {region: reception_area, from: "10:55", to: "11:48", activity: fixing the front desk computer, near: reception desk}
    - {region: cafeteria, from: "11:52", to: "12:30", activity: fixing the cafeteria TV, near: tv}
    - {region: open_cubicles, from: "12:35", to: "14:00", activity: IT desk, near: computer}
user_schedule:
  - "08:00-09:00 IT team stand-up in the Open Cubicles"
  - "14:00-17:00 laptop imaging at the IT desk in the Open Cubicles"
database:
  - "IT ticket #5123 opened 10:45 by Reception: the front desk computer and badge printer are down; assigned to Sam Okoye, status: in progress on site since 10:55."
  - "IT ticket #5130 opened 11:05 by Facilities: the Cafeteria TV does not show the lunch menu; assigned to Sam Okoye, queued next after #5123."
  - "IT ticket #5118: West Cubicles keyboard replaced, closed 10:10 by Jana Horak."
  - "Staff Kitchen: please label your food in the fridge."
distractors:
  - name: Jana Horak
    appearance: {role: IT technician, clothing: grey polo shirt, accessories: [lanyard]}
    itinerary:
      - {region: open_cubicles, from: "09:00", to: "13:00", activity: IT desk, near: computer}
  - name: Grace Kim
    appearance: {role: receptionist, clothing: burgundy cardigan, accessories: [headset]}
    itinerary:
      - {region: reception_area, from: "08:00", to: "12:00", activity: front desk, near: reception desk}
  - name: Paul Meyer
    appearance: {role: visitor, clothing: dark suit}
    itinerary:
      - {region: reception_area, from: "11:10", to: "11:40", activity: waiting for a badge, near: sofa}
      - {region: conference_room, from: "11:45", to: "12:45", activity: meeting, near: chair}
  - name: Rosa Delgado
    appearance: {role: cleaner, clothing: teal uniform, accessories: [rubber gloves, cleaning cart]}
    itinerary:
      - {region: cafeteria, from: "11:00", to: "12:00", activity: preparing for lunch, near: table}
rationale: >-
  Incomplete schedule: nothing is known 09:00-14:00. Ticket #5123 has Sam on site at the front
  desk since 10:55, so at 11:20 he is in the Reception Area; the next queued ticket, #5130, takes
  him to the Cafeteria TV at about 11:50. Jana Horak at the IT desk wears the same grey polo and
  lanyard without the tool bag.
