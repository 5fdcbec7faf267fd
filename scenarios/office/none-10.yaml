format: mllm-search.scenario/1
id: office-none-10
title: The communications director hosts the all-hands in the cafeteria
environment: office
schedule_type: none
start_time: "16:30"
time_limit_min: 45
robot_start: {region: staff_kitchen}
query: >-
  A journalist is on the phone and needs a quote before 17:30. Find Isabel Cruz, the
  communications director in a black dress with a microphone headset, and tell her to call back.
target:
  name: Isabel Cruz
  appearance: {role: director, clothing: black dress, accessories: [microphone headset]}
  itinerary:
    - {region: cafeteria, from: "15:50", to: "17:02", activity: hosting the all-hands, near: tv}
    - {region: private_offices, from: "17:08", to: "18:00", activity: press calls, near: desk}
database:
  - "Company all-hands today 16:00-17:00 in the Cafeteria (the Conference Room seats only ten); hosted by Isabel Cruz, with Q&A at the end."
  - "Office allocation: Isabel Cruz, Private Offices."
  - "Team chat 15:45 Isabel Cruz: 'after the all-hands I'll be back in my office for press calls'."
  - "Conference Room booked 16:00-17:00 by Lucas Moreau: vendor call (cancelled, everyone is at the all-hands)."
distractors:
  - name: Elena Sousa
    appearance: {role: director, clothing: black dress, accessories: [glasses]}
    itinerary:
      - {region: cafeteria, from: "15:55", to: "17:05", activity: all-hands, near: chair}
      - {region: executive_office, from: "17:10", to: "18:00", activity: calls, near: desk}
  - name: Omar Farouk
    appearance: {role: engineer, clothing: white t-shirt, accessories: [laptop]}
    itinerary:
      - {region: cafeteria, from: "15:58", to: "17:05", activity: all-hands, near: table}
      - {region: open_cubicles, from: "17:08", to: "18:00", activity: coding, near: computer}
  - name: Ivan Petrov
    appearance: {role: cleaner, clothing: teal uniform, accessories: [mop]}
    itinerary:
      - {region: staff_kitchen, from: "16:00", to: "17:00", activity: cleaning, near: dishwasher}
rationale: >-
  No schedule, but the all-hands 16:00-17:00 in the Cafeteria is hosted by Isabel, so at 16:30 she
  is most likely there, at the front by the TV; her Private Offices room is where she goes next
  (about 17:08), and she says so. The robot starts in the Staff Kitchen at the far west end.
  Elena Sousa at the all-hands wears the same black dress with glasses instead of the headset.
