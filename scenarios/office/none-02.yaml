format: mllm-search.scenario/1
id: office-none-02
title: A parcel for an account manager who is at a lunch-and-learn
environment: office
schedule_type: none
start_time: "12:40"
time_limit_min: 45
robot_start: {region: reception_area}
query: >-
  A courier left a parcel for Ingrid Solberg, an account manager in a lilac blouse with a silver
  watch. Take it to her; at this time she is usually at lunch.
target:
  name: Ingrid Solberg
  appearance: {role: account manager, clothing: lilac blouse, accessories: [silver watch]}
  itinerary:
    - {region: staff_kitchen, from: "12:25", to: "13:35", activity: lunch and learn, near: table}
    - {region: cubicles_east, from: "13:40", to: "17:00", activity: desk work, near: desk}
database:
  - "Lunch and learn today 12:30-13:30 in the Staff Kitchen: 'Intro to personal investing'; sign-ups Ingrid Solberg, Tom Reyes, Ella Novak, Carla Diaz."
  - "Desk allocation: Ingrid Solberg, East Cubicles desk E-7."
  - "Cafeteria lunch service 11:45-14:00; today's special is lasagne."
  - "Front desk 12:35: parcel for Ingrid Solberg signed for."
  - "North Meeting Rooms booked 12:00-13:00 by Julia Novak: client call."
distractors:
  - name: Ella Novak
    appearance: {role: account manager, clothing: lilac blouse}
    itinerary:
      - {region: staff_kitchen, from: "12:28", to: "13:30", activity: lunch and learn, near: chair}
      - {region: cubicles_west, from: "13:33", to: "17:00", activity: desk work, near: desk}
  - name: Carla Diaz
    appearance: {role: employee, clothing: white shirt, accessories: [silver watch]}
    itinerary:
      - {region: staff_kitchen, from: "12:30", to: "13:30", activity: lunch and learn, near: sofa}
  - name: Luis Ortega
    appearance: {role: employee, clothing: green polo shirt}
    itinerary:
      - {region: cafeteria, from: "12:15", to: "13:10", activity: lunch, near: table}
  - name: Sonia Reyes
    appearance: {role: account manager, clothing: lilac sweater, accessories: [silver watch]}
    itinerary:
      - {region: cafeteria, from: "12:20", to: "13:15", activity: lunch, near: table}
rationale: >-
  No schedule, but the query says she is at lunch and she signed up for today's 12:30-13:30 lunch
  and learn in the Staff Kitchen, so that is the most likely place; the Cafeteria (ordinary lunch)
  and her East Cubicles desk are the fallbacks. Ella Novak at the same session wears the same
  lilac blouse without a watch; Sonia Reyes in the Cafeteria has a watch but a lilac sweater.
